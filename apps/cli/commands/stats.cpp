// rgbd-bench stats: the harness's statistics (harness/metrics) for scripts, so that no script computes
// one of its own. One JSON request per line on stdin, one JSON answer per line on stdout, flushed, so a
// script starts one process and asks as many questions as it has (scripts/harness_stats.py):
//   {"statistic": "median" | "mean" | "rmse" | "quantile", "values": [...], "q": 0.9}   -> {"value"}
//   {"statistic": "mean_interval", "values": [...], "seed": 1, "resamples": 10000}
//                                                     -> {"value", "lo", "hi", "units"}  (bootstrap_mean)
//   {"statistic": "growth_exponent", "x": [...], "y": [...]}  -> {"value"}  (y = a x^b: b by least squares in logs)
//   {"statistic": "wilson", "k": 8, "n": 10}          -> {"value", "lo", "hi"}
//   {"statistic": "rate_difference", "k1", "n1", "k2", "n2"}  -> {"value", "lo", "hi"}  (Newcombe)
//   {"statistic": "poisson", "events": 3, "exposure": 2.0}    -> {"value", "lo", "hi"}  (Garwood)
// A number that cannot be computed (an empty input, one unit's interval) is null. A request that cannot
// be read answers {"error": "..."} and the next line is read as usual.
#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "apps/cli/command.hpp"
#include "harness/metrics/stats.hpp"
#include "harness/metrics/uncertainty.hpp"

namespace rgbd::cli {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json with_interval(double value, const Interval& i) {
  return {{"value", number(value)}, {"lo", number(i.lo)}, {"hi", number(i.hi)}};
}

size_t count(const nlohmann::json& request, const char* key) {
  const auto& v = request.at(key);
  if (!v.is_number_unsigned()) throw std::invalid_argument(std::string(key) + " must be a count (an integer >= 0)");
  return v.get<size_t>();
}

double share(size_t k, size_t n) { return n == 0 ? NAN : double(k) / double(n); }

nlohmann::json answer(const nlohmann::json& request) {
  const std::string statistic = request.at("statistic").get<std::string>();
  auto values = [&] { return request.at("values").get<std::vector<double>>(); };
  if (statistic == "median") return {{"value", number(median(values()))}};
  if (statistic == "mean") return {{"value", number(exact_mean(values()))}};
  if (statistic == "rmse") {
    const std::vector<double> v = values();
    return {{"value", v.empty() ? nlohmann::json(nullptr) : number(summarize(v).rmse)}};
  }
  if (statistic == "quantile") return {{"value", number(quantile(values(), request.at("q").get<double>()))}};
  if (statistic == "growth_exponent")
    return {{"value", number(growth_exponent(request.at("x").get<std::vector<double>>(),
                                             request.at("y").get<std::vector<double>>()))}};
  if (statistic == "mean_interval") {
    // Both are counts: a negative or fractional seed would otherwise be converted silently to another seed.
    const size_t seed = request.contains("seed") ? count(request, "seed") : 1;
    const size_t resamples = request.contains("resamples") ? count(request, "resamples") : 10000;
    if (seed > UINT32_MAX) throw std::invalid_argument("seed must fit in 32 bits (the generator's one-word key)");
    if (resamples < 2 || resamples > 10000000) throw std::invalid_argument("resamples must be 2 to 10000000");
    const MeanInterval m = bootstrap_mean(values(), uint32_t(seed), int(resamples));
    nlohmann::json out = with_interval(m.mean, m.interval);
    out["units"] = m.units;
    return out;
  }
  if (statistic == "wilson") {
    const size_t k = count(request, "k"), n = count(request, "n");
    return with_interval(share(k, n), wilson_interval(k, n));
  }
  if (statistic == "rate_difference") {
    const size_t k1 = count(request, "k1"), n1 = count(request, "n1"), k2 = count(request, "k2"), n2 = count(request, "n2");
    return with_interval(share(k1, n1) - share(k2, n2), newcombe_difference(k1, n1, k2, n2));
  }
  if (statistic == "poisson") {
    const size_t events = count(request, "events");
    const double exposure = request.at("exposure").get<double>();
    return with_interval(exposure > 0 ? double(events) / exposure : NAN, poisson_interval(events, exposure));
  }
  throw std::invalid_argument("unknown statistic '" + statistic +
                              "' (median, mean, rmse, quantile, mean_interval, wilson, rate_difference, poisson)");
}

}  // namespace

Command add_stats(CLI::App& app, Context&) {
  auto* c = app.add_subcommand("stats", "the harness's statistics for scripts: one JSON request per line on stdin "
                                        "(median, mean, rmse, quantile, mean_interval, wilson, rate_difference, poisson), "
                                        "one JSON answer per line on stdout");
  return {c, [] {
            for (std::string line; std::getline(std::cin, line);) {
              if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
              nlohmann::json out;
              try {
                out = answer(nlohmann::json::parse(line));
              } catch (const std::exception& e) {  // a malformed request: said, and the next one is read
                out = {{"error", e.what()}};
              }
              std::cout << out.dump() << std::endl;
            }
            return int(kOk);
          }};
}

}  // namespace rgbd::cli
