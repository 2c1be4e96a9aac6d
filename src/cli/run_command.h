#pragma once
// Runs one subcommand with the error handling every bench command shares: a bench::Error or any
// other exception becomes "bench CMD: error: ..." on stderr and exit code 2, never a library's
// own words (std::bad_alloc) or an abort.
namespace bench {
using CommandFunction = int (*)(int argc, char** argv);
int runCommand(const char* cmd, CommandFunction fn, int argc, char** argv);
}  // namespace bench
