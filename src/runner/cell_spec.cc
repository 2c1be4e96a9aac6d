#include "src/runner/cell_spec.h"

#include "src/io/eval_options.h"

namespace bench {

nlohmann::json CellSpec::toJson() const {
  return {{"dataset", dataset.toJson()},
          {"pipeline", pipeline.toJson()},
          {"repeat", repeat},
          {"seed", seed},
          {"threads", threads},
          {"timeout", timeout},
          {"evaluation", evalOptionsToJson(eval)},
          {"data_fingerprint", data_fingerprint}};
}

CellSpec CellSpec::fromJson(const nlohmann::json& j) {
  CellSpec c;
  c.dataset = DatasetSpec::fromJson(j.at("dataset"));
  c.pipeline = PipelineSpec::fromJson(j.at("pipeline"));
  c.repeat = j.at("repeat");
  c.seed = j.at("seed");
  c.threads = j.at("threads");
  c.timeout = j.at("timeout");
  c.eval = evalOptionsFromJson(j.at("evaluation"));
  c.data_fingerprint = j.value("data_fingerprint", "");
  return c;
}

std::string CellSpec::label() const { return dataset.name + " / " + pipeline.name + " #" + std::to_string(repeat); }

}  // namespace bench
