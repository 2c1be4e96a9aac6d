// The dataset catalogue (datasets/catalog.yaml, or any file BENCH_CATALOG names): parse and
// check, then the lookups `bench data` makes. bench::Error (with file:line) is the only way out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "src/data/catalog.h"
#include "src/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace bench;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Catalog c = parseCatalog(text, "fuzz.yaml");
    for (const CatalogEntry& e : c.entries) (void)e.pinned();
    if (!c.entries.empty()) (void)c.nearest(c.entries.back().name + "x");
  } catch (const Error&) {
  }
  return 0;
}
