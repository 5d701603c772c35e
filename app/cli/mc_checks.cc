#include "app/cli/mc_checks.h"

#include <memory>

#include "app/montecarlo/compare_batches.h"
#include "app/run/landing_score.h"

namespace lander::cli {
namespace {

namespace mc = lander::montecarlo;

constexpr const char* kGateHelp =
    "METRIC OP NUMBER (OP one of >= <= == != > <), checked on every variant once the batch is "
    "complete; exit 3 when one fails. METRIC: success, success_lower / success_upper (Wilson 95% "
    "bounds), errors, episodes, successes, site_gt_safe, failures.REASON (e.g. failures.crash), "
    "NAME_STAT for a distribution (slope_p95, touchdown_error_p95, tilt_median, ...; STAT median "
    "p5 p95 mean), with --baseline: regression_p, newly_failing, or the word no_regression "
    "(= regression_p>=0.05). repeat for more, e.g. --gate 'success_lower>=0.9' --gate errors==0";

// what failures.<reason> may name: every reason lander run reports, and a process error
std::vector<std::string> FailureReasonNames() {
  std::vector<std::string> names = {"error"};
  for (run::FailureReason reason : run::AllFailureReasons()) {
    if (reason != run::FailureReason::kNone) names.push_back(run::ToString(reason));
  }
  return names;
}

struct CompareArguments {
  std::string dir_a;
  std::string dir_b;
  mc::CheckOptions checks;
};

}  // namespace

void AddCheckOptions(CLI::App* command, mc::CheckOptions* checks) {
  checks->failure_reasons = FailureReasonNames();
  // one expression per --gate: a following SCENARIO stays the positional
  command->add_option("--gate", checks->gates, kGateHelp)->allow_extra_args(false);
  command->add_option("--baseline", checks->baseline,
                      "an earlier batch of the same scenario and seeds (e.g. the main branch's): "
                      "pair the episodes by seed, McNemar exact test, newly failing seeds");
  command->add_option("--junit", checks->junit,
                      "write JUnit XML: one testcase per episode and per gate");
}

Command AddMcCompareCommand(CLI::App* mc) {
  auto args = std::make_shared<CompareArguments>();
  CLI::App* cmd = mc->add_subcommand(
      "compare",
      "pair the episodes of two finished batches of the same scenario and seeds by seed (DIR_A "
      "the baseline): both succeed / only A / only B / both fail, McNemar exact p, the seeds "
      "that newly fail in B; runs nothing");
  cmd->add_option("DIR_A", args->dir_a, "the baseline batch directory")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("DIR_B", args->dir_b, "the batch directory compared with it")
      ->required()
      ->check(CLI::ExistingDirectory);
  args->checks.failure_reasons = FailureReasonNames();
  cmd->add_option("--gate", args->checks.gates, kGateHelp)->allow_extra_args(false);
  cmd->add_option("--junit", args->checks.junit,
                  "write JUnit XML of DIR_B: one testcase per episode and per gate");
  return {cmd, [args] { return mc::CompareBatches(args->dir_a, args->dir_b, args->checks); }};
}

}  // namespace lander::cli
