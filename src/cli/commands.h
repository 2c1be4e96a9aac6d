#pragma once
// The bench subcommands; each returns the process exit code.
namespace bench {
int cmdRun(int argc, char** argv);
int cmdEval(int argc, char** argv);
int cmdEvalRun(int argc, char** argv);
int cmdSynth(int argc, char** argv);
int cmdCell(int argc, char** argv);
int cmdTask(int argc, char** argv);
int cmdCollect(int argc, char** argv);
int cmdSummary(int argc, char** argv);
int cmdFeatures(int argc, char** argv);
int cmdC2M(int argc, char** argv);
int cmdCompare(int argc, char** argv);
int cmdReport(int argc, char** argv);
int cmdModel(int argc, char** argv);
int cmdData(int argc, char** argv);
int cmdParams(int argc, char** argv);
int cmdDb(int argc, char** argv);
int cmdHistory(int argc, char** argv);
int cmdBisect(int argc, char** argv);
}  // namespace bench
