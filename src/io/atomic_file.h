#pragma once
// Atomic file writes: content goes to a temporary sibling, then is renamed into place, so a
// reader never sees a half-written file under the final name.
#include <functional>
#include <ostream>
#include <string>

namespace bench {

void writeFileAtomic(const std::string& path, const std::string& content);
// Streams into a temporary sibling through `fill`, then renames.
void writeFileAtomic(const std::string& path, const std::function<void(std::ostream&)>& fill);

}  // namespace bench
