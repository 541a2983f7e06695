#include "bdda/regress/check.h"

#include <cstdlib>

namespace bdda::regress {

void inject_fault(Trace& trace) {
  for (std::size_t i = 1; i < trace.samples.size(); ++i) {
    const auto moved =
        std::llabs(static_cast<long long>(trace.samples[i].r[0]) - trace.samples[i - 1].r[0]);
    if (moved >= 2) trace.samples[i].r[0] += 1;
  }
}

std::string prefix_divergence(const Trace& reference, const Trace& actual) {
  if (actual.samples.size() > reference.samples.size())
    return std::to_string(actual.samples.size()) + " samples, more than the reference's " +
           std::to_string(reference.samples.size());
  Trace head;
  head.samples.assign(reference.samples.begin(),
                      reference.samples.begin() + static_cast<long>(actual.samples.size()));
  return first_divergence(head, actual);
}

std::string head_divergence(const Trace& reference, const Trace& actual) {
  if (actual.samples.size() < reference.samples.size())
    return std::to_string(actual.samples.size()) + " samples, fewer than the reference's " +
           std::to_string(reference.samples.size()) + " before the fault";
  Trace head;
  head.samples.assign(actual.samples.begin(),
                      actual.samples.begin() + static_cast<long>(reference.samples.size()));
  return first_divergence(reference, head);
}

Verdict judge(const Expected& expected, const Outcome& outcome) {
  Verdict v;
  v.cls = outcome.cls;
  v.expected_cls = expected.cls;
  v.check = expected.check;
  v.samples = outcome.trace.samples.size();
  v.reference_samples = expected.reference.samples.size();
  v.detail = outcome.detail;
  v.seconds = outcome.seconds;
  if (expected.check == Check::kEqual)
    v.divergence = first_divergence(expected.reference, outcome.trace);
  else if (expected.check == Check::kPrefix)
    v.divergence = prefix_divergence(expected.reference, outcome.trace);
  else if (expected.check == Check::kHead)
    v.divergence = head_divergence(expected.reference, outcome.trace);
  v.pass = v.cls == v.expected_cls && v.divergence.empty();
  return v;
}

nlohmann::json to_json(const Verdict& v) {
  return {
      {"pass", v.pass},
      {"class", v.cls},
      {"expected_class", v.expected_cls},
      {"check", to_string(v.check)},
      {"samples", v.samples},
      {"golden_samples", v.reference_samples},
      {"divergence", v.divergence.empty() ? nlohmann::json(nullptr) : nlohmann::json(v.divergence)},
      {"seconds", v.seconds},
      {"detail", v.detail}};
}

}  // namespace bdda::regress
