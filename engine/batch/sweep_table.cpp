// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/batch/sweep_table.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "posturelab/core/atomic_file.hpp"

namespace posturelab {
namespace {

using Json = nlohmann::ordered_json;

/// A field as RFC 4180 writes it: quoted (with "" for ") when it holds , " or a line break.
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

void appendLine(std::string& text, const std::vector<std::string>& fields) {
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (k > 0) text += ',';
    text += csvField(fields[k]);
  }
  text += '\n';
}

std::string readWholeFile(const std::filesystem::path& path, std::string& error) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    error = path.filename().string() + ": cannot read";
    return {};
  }
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

/// One shard file found in the folder.
struct ShardFile {
  SweepShard shard;
  std::string name;  ///< sweep-K-of-N.csv
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  Json info;
};

Result<ShardFile> readShard(const std::filesystem::path& directory, const SweepShard& shard) {
  ShardFile file;
  file.shard = shard;
  file.name = sweepTableName(shard);
  const std::string infoName = sweepInfoName(shard);
  std::string error;
  const std::string infoText = readWholeFile(directory / infoName, error);
  if (!error.empty()) return fail(infoName + ": missing (every shard's table has its .json beside it)");
  file.info = Json::parse(infoText, nullptr, false);
  const auto isInteger = [&](const char* key) {
    return file.info.contains(key) && file.info[key].is_number_integer();
  };
  if (file.info.is_discarded() || !file.info.is_object() || !file.info.contains("format") ||
      file.info["format"] != "posturelab-sweep" || !isInteger("shard") || !isInteger("shards") || !isInteger("runs"))
    return fail(infoName + ": not a posturelab sweep description");
  if (file.info.value("shard", 0) != shard.index || file.info.value("shards", 0) != shard.count)
    return fail(file.name + ": its .json describes shard " + std::to_string(file.info.value("shard", 0)) +
                " of " + std::to_string(file.info.value("shards", 0)) + " (a renamed or duplicated shard)");
  const std::string text = readWholeFile(directory / file.name, error);
  if (!error.empty()) return fail(error);
  std::istringstream lines(text);
  std::string line;
  bool first = true;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (line.empty()) continue;
    auto fields = splitCsvLine(line);
    if (!fields) return fail(file.name + ", line " + std::to_string(number) + ": " + fields.error());
    if (first) {
      file.header = std::move(fields.value());
      first = false;
      continue;
    }
    if (fields->size() != file.header.size())
      return fail(file.name + ", line " + std::to_string(number) + ": " + std::to_string(fields->size()) +
                  " fields, the header has " + std::to_string(file.header.size()));
    file.rows.push_back(std::move(fields.value()));
  }
  if (first) return fail(file.name + ": empty (no header)");
  return file;
}

std::optional<long long> runIndex(const std::string& text) {
  long long value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || ptr != end || value < 0) return std::nullopt;
  return value;
}

}  // namespace

std::vector<std::string> sweepColumns(const SweepGrid& grid) {
  std::vector<std::string> columns = {"run"};
  for (const SweepAxis& axis : grid.definition().axes) columns.push_back(axis.pointer);
  for (const char* name : {"controller", "plant", "status", "steps", "max_posture_error",
                           "rms_posture_error", "max_tip_error", "rms_tip_error", "max_abs_torque",
                           "spectral_radius", "sim_seconds"})
    columns.emplace_back(name);
  return columns;
}

std::string sweepTableName(const SweepShard& shard) {
  if (shard.count == 1) return "sweep.csv";
  return "sweep-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".csv";
}

std::string sweepInfoName(const SweepShard& shard) {
  std::string name = sweepTableName(shard);
  return name.substr(0, name.size() - 4) + ".json";
}

std::string sweepTableCsv(const SweepGrid& grid, const std::vector<SweepRow>& rows) {
  std::string text;
  appendLine(text, sweepColumns(grid));
  for (const SweepRow& row : rows) {
    std::vector<std::string> fields = {std::to_string(row.run)};
    fields.insert(fields.end(), row.values.begin(), row.values.end());
    fields.emplace_back(toString(row.controller));
    fields.push_back(row.plant);
    fields.emplace_back(toString(row.status));
    fields.push_back(std::to_string(row.steps));
    for (double v : {row.summary.maxPostureError, row.summary.rmsPostureError, row.summary.maxTipError,
                     row.summary.rmsTipError, row.summary.maxAbsTorque})
      fields.push_back(shortestNumberText(v));
    fields.push_back(row.spectralRadius ? shortestNumberText(*row.spectralRadius) : std::string());
    fields.push_back(shortestNumberText(row.simSeconds));
    appendLine(text, fields);
  }
  return text;
}

std::string sweepInfoJson(const SweepGrid& grid, const SweepShard& shard) {
  const SweepDefinition& definition = grid.definition();
  Json info;
  info["format"] = "posturelab-sweep";
  info["version"] = 1;
  info["scene"] = definition.sceneLabel;
  info["fingerprint"] = grid.fingerprint();
  info["runs"] = grid.runs();
  info["shard"] = shard.index;
  info["shards"] = shard.count;
  info["columns"] = sweepColumns(grid);
  Json axes = Json::array();
  for (const SweepAxis& axis : definition.axes) {
    Json values = Json::array();
    for (const SweepValue& value : axis.values) values.push_back(value.label);
    axes.push_back({{"pointer", axis.pointer}, {"values", std::move(values)}});
  }
  info["axes"] = std::move(axes);
  Json controllers = Json::array();
  for (ControllerType c : definition.controllers) controllers.push_back(std::string(toString(c)));
  info["controllers"] = std::move(controllers);
  info["plant"] = definition.plant ? std::string(toString(*definition.plant)) : std::string("scene");
  return info.dump(2) + "\n";
}

Result<std::vector<std::string>> splitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quoted) {
      if (c == '"' && k + 1 < line.size() && line[k + 1] == '"') {
        field += '"';
        ++k;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  if (quoted) return fail("unterminated quote");
  fields.push_back(std::move(field));
  return fields;
}

Result<SweepMergeResult> mergeSweepShards(const std::string& directoryName) {
  const std::filesystem::path directory(directoryName);
  std::error_code error;
  if (!std::filesystem::is_directory(directory, error))
    return fail(directoryName + ": not a folder");
  // sweep-K-of-N.csv, every one found
  const std::regex pattern(R"(sweep-([0-9]+)-of-([0-9]+)\.csv)");
  std::map<int, std::map<int, std::string>> found;  // N → K → name
  for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    std::smatch match;
    if (!std::regex_match(name, match, pattern)) continue;
    const long long k = std::stoll(match[1].str().substr(0, 9));
    const long long n = std::stoll(match[2].str().substr(0, 9));
    if (n < 2 || k < 1 || k > n) return fail(name + ": not a shard name (expected sweep-K-of-N.csv with 1 ≤ K ≤ N, N ≥ 2)");
    const SweepShard shard{static_cast<int>(k), static_cast<int>(n)};
    if (sweepTableName(shard) != name)
      return fail(name + ": duplicates " + sweepTableName(shard) + " (the same shard written differently)");
    found[shard.count][shard.index] = name;
  }
  if (error) return fail(directoryName + ": cannot list (" + error.message() + ")");
  if (found.empty()) return fail(directoryName + ": no shard tables sweep-K-of-N.csv");
  if (found.size() > 1) {
    const std::string a = found.begin()->second.begin()->second;
    const std::string b = std::next(found.begin())->second.begin()->second;
    return fail(b + ": a shard of " + std::to_string(std::next(found.begin())->first) + ", but " + a +
                " is a shard of " + std::to_string(found.begin()->first) + " (shards of different sweeps)");
  }
  const int count = found.begin()->first;
  for (int k = 1; k <= count; ++k)
    if (!found.begin()->second.count(k)) return fail(sweepTableName({k, count}) + ": missing");

  std::vector<ShardFile> shards;
  for (int k = 1; k <= count; ++k) {
    auto shard = readShard(directory, {k, count});
    if (!shard) return shard.failure();
    shards.push_back(std::move(shard.value()));
  }
  const ShardFile& reference = shards.front();
  const long long runs = reference.info["runs"].get<long long>();
  if (runs < 0 || runs > kMaxSweepRuns) return fail(sweepInfoName(reference.shard) + ": bad run count");
  std::vector<const std::vector<std::string>*> ordered(static_cast<std::size_t>(runs), nullptr);
  for (const ShardFile& shard : shards) {
    Json a = shard.info, b = reference.info;
    a.erase("shard");
    b.erase("shard");
    if (a != b)
      return fail(shard.name + ": a different sweep than " + reference.name + " (scene, grid, controllers or plant differ)");
    if (shard.header != reference.header)
      return fail(shard.name + ": its header differs from " + reference.name + "'s");
    for (const auto& row : shard.rows) {
      const auto run = runIndex(row.front());
      if (!run || *run >= runs)
        return fail(shard.name + ": run '" + row.front() + "' is not a run of this sweep (0 … " +
                    std::to_string(runs - 1) + ")");
      if (!shard.shard.owns(*run))
        return fail(shard.name + ": holds run " + std::to_string(*run) + ", which belongs to shard " +
                    std::to_string(*run % count + 1) + " of " + std::to_string(count));
      if (ordered[static_cast<std::size_t>(*run)] != nullptr)
        return fail(shard.name + ": run " + std::to_string(*run) + " appears twice");
      ordered[static_cast<std::size_t>(*run)] = &row;
    }
  }
  for (long long r = 0; r < runs; ++r)
    if (ordered[static_cast<std::size_t>(r)] == nullptr)
      return fail(sweepTableName({static_cast<int>(r % count) + 1, count}) + ": run " + std::to_string(r) +
                  " is missing (an unfinished shard?)");

  std::string text;
  appendLine(text, reference.header);
  for (const auto* row : ordered) appendLine(text, *row);
  Json info = reference.info;
  info["shard"] = 1;
  info["shards"] = 1;
  SweepMergeResult result;
  result.shards = count;
  result.rows = runs;
  result.tablePath = (directory / "sweep.csv").string();
  result.infoPath = (directory / "sweep.json").string();
  StagedFiles files;
  if (auto staged = files.stage(result.tablePath, text); !staged) return staged.failure();
  if (auto staged = files.stage(result.infoPath, info.dump(2) + "\n"); !staged) return staged.failure();
  if (auto committed = files.commit(); !committed) return committed.failure();
  return result;
}

}  // namespace posturelab
