#include "runs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <zlib.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace swarm::report {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

// train.csv, or train.csv.gz when only that exists (the committed runs and experiments keep
// their training logs compressed).
std::string read_csv_text(fs::path& path) {
  if (!fs::exists(path) && fs::exists(path.string() + ".gz")) {
    path += ".gz";
    gzFile f = gzopen(path.c_str(), "rb");
    if (f == nullptr) throw std::runtime_error(path.string() + ": cannot open");
    std::string text;
    char buf[1 << 16];
    int n = 0;
    while ((n = gzread(f, buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
    int err = 0;
    const char* msg = gzerror(f, &err);
    const std::string why = n < 0 ? msg : "";
    gzclose(f);
    if (n < 0) throw std::runtime_error(path.string() + ": " + why);
    return text;
  }
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void read_csv(fs::path path, Run& r) {
  std::istringstream in(read_csv_text(path));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  for (const auto& h : header) {
    if (h.rfind("reward_", 0) == 0) ++r.agents;
  }
  if (std::find(header.begin(), header.end(), "episode") == header.end())
    throw std::runtime_error(path.string() + ":1: no 'episode' column");
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto cells = split(rows[k]);
    const std::string where = path.string() + ":" + std::to_string(k + 2);
    if (cells.size() != header.size()) {
      // Only the last row can be cut short (a run stopped mid-write); anything else is damage.
      if (k + 1 == rows.size()) break;
      throw std::runtime_error(where + ": " + std::to_string(cells.size()) + " cells, the header has " +
                               std::to_string(header.size()));
    }
    for (std::size_t i = 0; i < header.size(); ++i) {
      try {
        r.cols[header[i]].push_back(std::stod(cells[i]));
      } catch (const std::exception&) {
        throw std::runtime_error(where + ": " + header[i] + ": not a number: '" + cells[i] + "'");
      }
    }
  }
  if (r.cols["episode"].empty()) throw std::runtime_error(path.string() + ": no episodes");
}

}  // namespace

json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

Run read_run(const fs::path& dir, const std::string& mission, const std::string& variant, int seed) {
  Run r;
  r.mission = mission;
  r.variant = variant;
  r.seed = seed;
  r.dir = dir;
  read_csv(dir / "train.csv", r);
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string f = entry.path().filename().string();
    if (f.rfind("eval", 0) == 0 && entry.path().extension() == ".json")
      r.evals[entry.path().stem().string()] = read_json(entry.path());
  }
  std::ifstream log(dir / "train.log");
  for (std::string line; std::getline(log, line);) {
    std::smatch m;
    static const std::regex done("done: [0-9]+ episodes, .* ([0-9.]+) s \\(");
    if (std::regex_search(line, m, done)) r.train_seconds = std::stod(m[1]);
  }
  if (!r.evals.count("eval")) throw std::runtime_error((dir / "eval.json").string() + ": missing");
  return r;
}

std::vector<double> column(const Run& r, const std::string& name) {
  const auto n = r.cols.at("episode").size();
  std::vector<double> out(n, 0.0);
  auto add = [&](const std::string& c, double w) {
    const auto it = r.cols.find(c);
    if (it == r.cols.end()) throw std::runtime_error((r.dir / "train.csv").string() + ": no column " + c);
    for (std::size_t i = 0; i < n; ++i) out[i] += w * it->second[i];
  };
  if (name == "team_reward") {
    for (int i = 0; i < r.agents; ++i) add("reward_" + std::to_string(i), 1.0);
  } else if (name == "pursuer_reward") {  // roundup: all agents but the last are pursuers
    for (int i = 0; i + 1 < r.agents; ++i) add("reward_" + std::to_string(i), 1.0 / (r.agents - 1));
  } else if (name == "target_reward") {
    add("reward_" + std::to_string(r.agents - 1), 1.0);
  } else {
    add(name, 1.0);
  }
  return out;
}

namespace {

std::vector<double> smooth(const std::vector<double>& v, int window, int stride, std::vector<double>* xs) {
  std::vector<double> out;
  double sum = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    sum += v[i];
    if (i >= static_cast<std::size_t>(window)) sum -= v[i - window];
    const std::size_t n = std::min<std::size_t>(i + 1, window);
    if ((i + 1) % stride == 0) {
      out.push_back(sum / n);
      if (xs) xs->push_back(static_cast<double>(i + 1));
    }
  }
  return out;
}

}  // namespace

plot::Series over_seeds(const std::vector<const Run*>& runs, const std::string& col, const std::string& name,
                        int window, int stride) {
  plot::Series s;
  s.name = name;
  std::vector<std::vector<double>> curves;
  for (const Run* r : runs) {
    std::vector<double> xs;
    curves.push_back(smooth(column(*r, col), window, stride, &xs));
    if (xs.size() > s.x.size()) s.x = xs;
  }
  std::size_t len = s.x.size();
  for (const auto& c : curves) len = std::min(len, c.size());
  s.x.resize(len);
  for (std::size_t i = 0; i < len; ++i) {
    double sum = 0, lo = INFINITY, hi = -INFINITY;
    for (const auto& c : curves) {
      sum += c[i];
      lo = std::min(lo, c[i]);
      hi = std::max(hi, c[i]);
    }
    s.mean.push_back(sum / curves.size());
    if (curves.size() > 1) {
      s.lo.push_back(lo);
      s.hi.push_back(hi);
    }
  }
  return s;
}

std::optional<double> eval_value(const json& e, const std::string& key) {
  if (!e.is_object() || !e.contains(key)) return std::nullopt;
  const json& v = e.at(key);
  if (v.is_number()) return v.get<double>();
  if (v.is_object() && v.contains("mean") && v.at("mean").is_number()) return v.at("mean").get<double>();
  return std::nullopt;
}

Across across_values(const std::vector<double>& xs) {
  // Two-sided 95% quantiles of Student's t for 1..10 degrees of freedom, then the normal.
  static const double t95[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228};
  Across a;
  a.n = static_cast<int>(xs.size());
  if (a.n == 0) return a;
  for (double x : xs) a.mean += x;
  a.mean /= a.n;
  if (a.n > 1) {
    double v = 0;
    for (double x : xs) v += (x - a.mean) * (x - a.mean);
    a.sd = std::sqrt(v / (a.n - 1));
    const double t = a.n - 1 <= 10 ? t95[a.n - 2] : 1.96;
    a.ci95 = t * a.sd / std::sqrt(static_cast<double>(a.n));
  }
  return a;
}

Across across(const std::vector<const Run*>& runs, const std::string& eval_name, const std::string& key) {
  std::vector<double> xs;
  for (const Run* r : runs) {
    const auto it = r->evals.find(eval_name);
    if (it == r->evals.end()) return {};
    const auto v = eval_value(it->second, key);
    if (!v) return {};
    xs.push_back(*v);
  }
  return across_values(xs);
}

double episodes_to_90(const plot::Series& s) {
  if (s.mean.size() < 2) return NAN;
  const double a = s.mean.front(), b = s.mean.back();
  for (std::size_t i = 0; i < s.mean.size(); ++i) {
    if ((b - a) * (s.mean[i] - (a + 0.9 * (b - a))) >= 0) return s.x[i];
  }
  return NAN;
}

std::string fmt(double x, int prec) {
  if (!std::isfinite(x)) return "missing";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", prec, x);
  return buf;
}

}  // namespace swarm::report
