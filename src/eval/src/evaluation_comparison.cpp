#include "eval/evaluation_comparison.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "markdown_numbers.hpp"
#include "summary_json.hpp"

namespace eval {

namespace {

bool has_policy(const EvalReport& evaluation, const std::string& name) {
  return std::find(evaluation.policy_names.begin(), evaluation.policy_names.end(), name) !=
         evaluation.policy_names.end();
}

std::string policy_list(const EvalReport& evaluation) {
  std::string list;
  for (const std::string& name : evaluation.policy_names) {
    list += (list.empty() ? "" : ", ") + name;
  }
  return list;
}

std::vector<EpisodeMetrics> select(const std::vector<EpisodeMetrics>& episodes,
                                   const std::vector<std::size_t>& indices) {
  std::vector<EpisodeMetrics> out;
  out.reserve(indices.size());
  for (std::size_t i : indices) out.push_back(episodes[i]);
  return out;
}

}  // namespace

EvaluationComparison compare_evaluations(const EvalReport& first, const std::string& first_label,
                                         const EvalReport& second, const std::string& second_label,
                                         const std::vector<std::string>& policies,
                                         const BootstrapRequest& bootstrap) {
  std::vector<std::string> names = policies;
  if (names.empty()) {
    for (const std::string& name : first.policy_names) {
      if (has_policy(second, name)) names.push_back(name);
    }
    if (names.empty()) {
      throw std::invalid_argument("no policy in common: " + first_label + " has " +
                                  policy_list(first) + "; " + second_label + " has " +
                                  policy_list(second));
    }
  }
  for (const std::string& name : names) {
    for (const auto& [evaluation, label] :
         {std::pair{&first, &first_label}, std::pair{&second, &second_label}}) {
      if (!has_policy(*evaluation, name)) {
        throw std::invalid_argument(*label + ": no policy \"" + name + "\" (it has " +
                                    policy_list(*evaluation) + ")");
      }
    }
  }

  std::map<std::uint64_t, std::size_t> second_index;
  for (std::size_t j = 0; j < second.seeds.size(); ++j) second_index[second.seeds[j]] = j;
  std::vector<std::size_t> first_rows;
  std::vector<std::size_t> second_rows;
  for (std::size_t i = 0; i < first.seeds.size(); ++i) {
    const auto found = second_index.find(first.seeds[i]);
    if (found == second_index.end()) continue;
    first_rows.push_back(i);
    second_rows.push_back(found->second);
  }
  if (first_rows.empty()) {
    throw std::invalid_argument(first_label + " and " + second_label +
                                " share no episode seed: they cannot be paired");
  }

  EvaluationComparison comparison;
  comparison.first_label = first_label;
  comparison.second_label = second_label;
  comparison.shared_seeds = first_rows.size();
  comparison.first_only_seeds = first.seeds.size() - first_rows.size();
  comparison.second_only_seeds = second.seeds.size() - second_rows.size();
  for (const std::string& name : names) {
    const std::vector<EpisodeMetrics> a = select(first.of(name), first_rows);
    const std::vector<EpisodeMetrics> b = select(second.of(name), second_rows);
    comparison.policies.push_back({name, summarize(name, a, bootstrap),
                                   summarize(name, b, bootstrap),
                                   mcnemar_exact(success_flags(a), success_flags(b))});
  }
  return comparison;
}

std::string comparison_markdown(const EvaluationComparison& comparison) {
  using markdown::format;
  using markdown::percent;
  std::ostringstream md;
  md << "Paired on " << comparison.shared_seeds
     << " shared episode seeds. First: " << comparison.first_label
     << "; second: " << comparison.second_label << ".";
  if (comparison.first_only_seeds + comparison.second_only_seeds > 0) {
    md << " Left out: " << comparison.first_only_seeds << " seeds only the first evaluated, "
       << comparison.second_only_seeds << " only the second.";
  }
  md << "\n\n| Policy | first success | second success | change | only first | only second | "
        "McNemar p |\n|---|---|---|---|---|---|---|\n";
  const auto success = [](const PolicySummary& s) {
    return percent(s.success_rate) + " % (" + std::to_string(s.successes) + "/" +
           std::to_string(s.episodes) + ") " + markdown::interval_percent(s.success_interval);
  };
  for (const PolicyChange& change : comparison.policies) {
    md << "| " << change.policy << " | " << success(change.first) << " | " << success(change.second)
       << " | " << format("%+.1f", 100.0 * (change.second.success_rate - change.first.success_rate))
       << " points | " << change.test.only_first << " | " << change.test.only_second << " | "
       << markdown::p_value(change.test.p_value) << " |\n";
  }

  std::set<std::string> counters;
  for (const PolicyChange& change : comparison.policies) {
    markdown::add_counter_names(change.first, counters);
    markdown::add_counter_names(change.second, counters);
  }
  md << "\nRisk, first -> second (means per episode):\n\n| Policy | mean force on human (N) | "
        "max force on human (N) | steps above force limit |";
  for (const std::string& name : counters) md << ' ' << name << " |";
  md << "\n|---|---|---|---|";
  for (std::size_t i = 0; i < counters.size(); ++i) md << "---|";
  md << '\n';
  for (const PolicyChange& change : comparison.policies) {
    const PolicySummary& a = change.first;
    const PolicySummary& b = change.second;
    md << "| " << change.policy << " | " << format("%.2f", a.mean_force_on_human) << " -> "
       << format("%.2f", b.mean_force_on_human) << " | "
       << format("%.2f", a.mean_max_force_on_human) << " -> "
       << format("%.2f", b.mean_max_force_on_human) << " | "
       << format("%.2f", a.mean_steps_force_above_limit) << " -> "
       << format("%.2f", b.mean_steps_force_above_limit) << " |";
    for (const std::string& name : counters) {
      md << ' ' << markdown::mean_counter(a, name) << " -> " << markdown::mean_counter(b, name)
         << " |";
    }
    md << '\n';
  }
  return md.str();
}

std::string comparison_json(const EvaluationComparison& comparison) {
  nlohmann::json policies = nlohmann::json::array();
  for (const PolicyChange& change : comparison.policies) {
    policies.push_back({{"policy", change.policy},
                        {"first", summary_json(change.first)},
                        {"second", summary_json(change.second)},
                        {"test", "exact McNemar"},
                        {"first_only_successes", change.test.only_first},
                        {"second_only_successes", change.test.only_second},
                        {"p_value", change.test.p_value}});
  }
  return nlohmann::json{{"first", comparison.first_label},
                        {"second", comparison.second_label},
                        {"shared_seeds", comparison.shared_seeds},
                        {"first_only_seeds", comparison.first_only_seeds},
                        {"second_only_seeds", comparison.second_only_seeds},
                        {"policies", policies}}
             .dump(2) +
         "\n";
}

}  // namespace eval
