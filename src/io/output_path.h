#pragma once
// Output paths that would destroy what a command reads: every command with an output path checks
// it here before it writes anything.
#include <string>
#include <vector>

namespace bench {

// Throws "`what`: OUT is also the input IN" when `out` names the same file as one of `inputs`
// (the same path, a link to it, or a hard link).
void refuseOverwritingInputs(const std::string& out, const std::vector<std::string>& inputs, const std::string& what);

// Throws `message` when `out` lies inside the folder `dir`.
void refuseInside(const std::string& out, const std::string& dir, const std::string& message);

}  // namespace bench
