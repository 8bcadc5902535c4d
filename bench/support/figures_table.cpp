// figures_table: writes the figures table of docs/performance.md from Google Benchmark's JSON
// output (what `./dev bench` runs it on), so that the figures are the benchmarks' own and say
// when, at which commit and on which machine each was measured.
//
//   figures_table RESULTS_DIR DOC COMMIT VERSION
//
// Every RESULTS_DIR/PROGRAM.json (benchmark_out) gives one row per benchmark run (the median
// when repetitions were asked for). The rows replace those of the same program and benchmark
// between DOC's markers "<!-- figures:begin -->" and "<!-- figures:end -->"; rows of benchmarks
// not run this time are kept with their own date and commit. Exit 2 with a message naming the
// file on a missing marker or unreadable output.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

constexpr const char* kBegin = "<!-- figures:begin -->";
constexpr const char* kEnd = "<!-- figures:end -->";
constexpr const char* kHeader =
    "| program | benchmark | time | CPU time | iterations | counters | measured |\n"
    "| --- | --- | --- | --- | --- | --- | --- |\n";

struct Failure {
  std::string message;
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  if (!in)
    throw Failure{path.string() + ": cannot be read"};
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string threeDigits(double v) {
  char text[32];
  const double magnitude = std::fabs(v);
  std::snprintf(text, sizeof text,
                magnitude >= 100  ? "%.0f"
                : magnitude >= 10 ? "%.1f"
                                  : "%.3g",
                v);
  return text;
}

std::string counters(const nlohmann::json& run) {
  static const std::vector<std::string> kNotCounters = {"name",
                                                        "family_index",
                                                        "per_family_instance_index",
                                                        "run_name",
                                                        "run_type",
                                                        "repetitions",
                                                        "repetition_index",
                                                        "threads",
                                                        "iterations",
                                                        "real_time",
                                                        "cpu_time",
                                                        "time_unit",
                                                        "aggregate_name",
                                                        "aggregate_unit",
                                                        "label",
                                                        "error_occurred",
                                                        "error_message"};
  std::string out;
  for (const auto& [key, value] : run.items()) {
    if (std::find(kNotCounters.begin(), kNotCounters.end(), key) != kNotCounters.end() ||
        !value.is_number())
      continue;
    out += (out.empty() ? "" : ", ") + key + " " + threeDigits(value.get<double>());
  }
  if (run.contains("label"))
    out += (out.empty() ? "" : "; ") + run["label"].get<std::string>();
  return out;
}

// The rows of one program's output, keyed "program benchmark".
std::vector<std::pair<std::string, std::string>> rowsOf(const fs::path& file,
                                                        const std::string& measured) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(readFile(file));
  } catch (const nlohmann::json::exception& e) {
    throw Failure{file.string() + ": not Google Benchmark's JSON output (" + e.what() + ")"};
  }
  const std::string program = file.stem().string();
  const auto& context = doc.at("context");
  std::ostringstream where;
  where << measured << ", " << context.value("num_cpus", 0) << " CPUs at "
        << context.value("mhz_per_cpu", 0) << " MHz";
  if (context.contains("load_avg") && !context["load_avg"].empty())
    where << ", load " << threeDigits(context["load_avg"][0].get<double>());
  std::vector<std::pair<std::string, std::string>> rows;
  bool aggregates = false;
  for (const auto& run : doc.at("benchmarks"))
    aggregates |= run.value("run_type", "") == "aggregate";
  for (const auto& run : doc.at("benchmarks")) {
    if (aggregates ? run.value("aggregate_name", "") != "median"
                   : run.value("run_type", "iteration") != "iteration")
      continue;
    const std::string name = run.value("run_name", run.value("name", "?"));
    std::ostringstream row;
    if (run.value("error_occurred", false)) {
      row << "| " << program << " | `" << name << "` | failed: " << run.value("error_message", "")
          << " | | | | " << where.str() << " |\n";
    } else {
      const std::string unit = run.value("time_unit", "ns");
      row << "| " << program << " | `" << name << "` | "
          << threeDigits(run.at("real_time").get<double>()) << ' ' << unit << " | "
          << threeDigits(run.at("cpu_time").get<double>()) << ' ' << unit << " | "
          << run.value("iterations", 0) << " | " << counters(run) << " | " << where.str() << " |\n";
    }
    rows.emplace_back(program + " " + name, row.str());
  }
  return rows;
}

// "program benchmark" of a table row "| program | `benchmark` | ...".
std::string keyOf(const std::string& row) {
  std::vector<std::string> cells;
  std::istringstream in(row);
  for (std::string cell; std::getline(in, cell, '|');)
    cells.push_back(cell);
  if (cells.size() < 3)
    return {};
  const auto trim = [](std::string s) {
    s.erase(0, s.find_first_not_of(" `"));
    s.erase(s.find_last_not_of(" `") + 1);
    return s;
  };
  return trim(cells[1]) + " " + trim(cells[2]);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: figures_table RESULTS_DIR DOC COMMIT VERSION\n";
    return 2;
  }
  try {
    const fs::path results = argv[1], doc = argv[2];
    const std::string measured = std::string(argv[4]) + " at " + argv[3];
    std::string text = readFile(doc);
    const std::size_t begin = text.find(kBegin), end = text.find(kEnd);
    if (begin == std::string::npos || end == std::string::npos || end < begin)
      throw Failure{doc.string() + ": no \"" + kBegin + "\" ... \"" + kEnd + "\" block"};
    // The rows there now, in order; then this run's, replacing or added.
    std::vector<std::pair<std::string, std::string>> rows;
    std::istringstream old(text.substr(begin, end - begin));
    for (std::string line; std::getline(old, line);) {
      if (line.rfind("| bench_", 0) == 0)
        rows.emplace_back(keyOf(line), line + "\n");
    }
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(results)) {
      // A program none of whose benchmarks matched the filter writes an empty file.
      if (entry.path().extension() == ".json" && entry.file_size() > 0)
        files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
      for (auto& [key, row] : rowsOf(file, measured)) {
        const auto it = std::find_if(rows.begin(), rows.end(),
                                     [&key](const auto& r) { return r.first == key; });
        if (it != rows.end())
          it->second = row;
        else
          rows.emplace_back(key, row);
      }
    }
    std::ostringstream table;
    table << kBegin << "\n" << kHeader;
    for (const auto& [key, row] : rows)
      table << row;
    text.replace(begin, end - begin, table.str());
    std::ofstream out(doc);
    out << text;
    if (!out)
      throw Failure{doc.string() + ": cannot be written"};
    std::cout << doc.string() << ": " << rows.size() << " figures (" << files.size()
              << " programs' output read)\n";
    return 0;
  } catch (const Failure& f) {
    std::cerr << "figures_table: " << f.message << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "figures_table: " << e.what() << '\n';
    return 2;
  }
}
