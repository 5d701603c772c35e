#include "app/montecarlo/submit_record.h"

#include <fstream>

namespace lander::montecarlo {

nlohmann::json SubmitRecord::ToJson() const {
  nlohmann::json list = nlohmann::json::array();
  for (const Submission& s : submissions)
    list.push_back({{"array_job", s.array_job}, {"merge_job", s.merge_job}, {"shards", s.shards}});
  return {{"batch", batch.ToJson()}, {"shards", shards}, {"submissions", list}};
}

std::optional<SubmitRecord> SubmitRecord::FromJson(const nlohmann::json& j, std::string* error) {
  try {
    SubmitRecord record;
    std::string why;
    const std::optional<Manifest> batch = Manifest::FromJson(j.at("batch"), &why);
    if (!batch) throw std::invalid_argument("batch: " + why);
    record.batch = *batch;
    record.shards = j.at("shards").get<int>();
    if (record.shards < 1) throw std::invalid_argument("shards < 1");
    for (const nlohmann::json& s : j.at("submissions")) {
      record.submissions.push_back({s.at("array_job").get<std::string>(),
                                    s.at("merge_job").get<std::string>(),
                                    s.at("shards").get<std::vector<int>>()});
    }
    return record;
  } catch (const std::exception& e) {
    *error = e.what();
    return std::nullopt;
  }
}

std::optional<SubmitRecord> ReadSubmitRecord(const SubmitLayout& layout, std::string* error) {
  std::ifstream in(layout.Record());
  if (!in) {
    *error = layout.Record().string() + ": no such file (not a `lander mc submit` directory)";
    return std::nullopt;
  }
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  std::string why = "not JSON";
  std::optional<SubmitRecord> record =
      j.is_discarded() ? std::nullopt : SubmitRecord::FromJson(j, &why);
  if (!record) *error = layout.Record().string() + ": unreadable: " + why;
  return record;
}

std::string ArrayList(const std::vector<int>& tasks) {
  bool consecutive = !tasks.empty();
  for (size_t i = 1; i < tasks.size(); ++i) consecutive &= tasks[i] == tasks[i - 1] + 1;
  if (consecutive && tasks.size() > 1)
    return std::to_string(tasks.front()) + "-" + std::to_string(tasks.back());
  std::string list;
  for (int t : tasks) {
    if (!list.empty()) list += ',';
    list += std::to_string(t);
  }
  return list;
}

}  // namespace lander::montecarlo
