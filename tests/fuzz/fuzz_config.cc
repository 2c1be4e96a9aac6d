// The whole config: every section (datasets, pipelines, evaluation, executor), every check, the
// pipelines' params read by their types' tables (pipelines/pipeline_types.h, light: no pipeline
// is built). bench::Error is fine; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "src/config/config.h"
#include "src/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace bench;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const RunConfig c = parseConfig(text, "fuzz.yaml");
    for (const auto& d : c.datasets) (void)DatasetSpec::fromJson(d.toJson());
    for (const auto& p : c.pipelines) (void)PipelineSpec::fromJson(p.toJson());
    (void)evalOptionsFromJson(evalOptionsToJson(c.eval));
  } catch (const Error&) {
  }
  return 0;
}
