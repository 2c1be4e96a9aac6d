#include "src/cli/help.h"

#include <cstdio>

#include "src/cli/args.h"
#include "src/util/error.h"

namespace bench {

extern const char* const kCliMarkdown;  // docs/cli.md (generated/cli_md.cc)

namespace {

const std::string kHeading = "\n## `bench ";

// The text block of the section that starts at `at` (just after its heading's name).
std::string blockAfter(const std::string& md, std::size_t at) {
  const std::size_t open = md.find("```text\n", at);
  const std::size_t next = md.find(kHeading, at);
  if (open == std::string::npos || (next != std::string::npos && open > next)) throw Error("docs/cli.md: a section without its ```text block");
  const std::size_t begin = open + 8, end = md.find("\n```", begin);
  if (end == std::string::npos) throw Error("docs/cli.md: a ```text block that does not end");
  return md.substr(begin, end - begin + 1);  // with its last newline
}

}  // namespace

std::vector<std::string> helpCommands() {
  const std::string md = kCliMarkdown;
  std::vector<std::string> out;
  for (std::size_t at = md.find(kHeading); at != std::string::npos; at = md.find(kHeading, at + 1)) {
    const std::size_t b = at + kHeading.size(), e = md.find('`', b);
    out.push_back(md.substr(b, e - b));
  }
  return out;
}

std::string commandHelp(const std::string& command, const std::map<std::string, std::string>& fill) {
  const std::string md = kCliMarkdown;
  const std::size_t at = md.find(kHeading + command + "`\n");
  if (at == std::string::npos) throw Error("bench " + command + ": no help in docs/cli.md");
  std::string text = blockAfter(md, at + kHeading.size());
  for (const auto& [name, value] : fill) {
    const std::string key = "{" + name + "}";
    for (std::size_t p = text.find(key); p != std::string::npos; p = text.find(key, p + value.size())) text.replace(p, key.size(), value);
  }
  // A filled-in table ends with its own newline.
  if (text.size() >= 2 && text[text.size() - 1] == '\n' && text[text.size() - 2] == '\n') text.pop_back();
  return text;
}

bool printHelp(int argc, char** argv, const std::string& command, const std::map<std::string, std::string>& fill) {
  if (!wantsHelp(argc, argv)) return false;
  std::fputs(commandHelp(command, fill).c_str(), stdout);
  return true;
}

}  // namespace bench
