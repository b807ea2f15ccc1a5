#include "vtr/map/experience.hpp"

#include <array>
#include <utility>

namespace vtr::map {
namespace {

template <typename E, std::size_t N>
std::optional<E> parse(const std::array<std::pair<E, const char*>, N>& names,
                       const std::string& text) {
  for (const auto& [value, name] : names)
    if (text == name) return value;
  return std::nullopt;
}

template <typename E, std::size_t N>
const char* name(const std::array<std::pair<E, const char*>, N>& names, E value) {
  for (const auto& [v, n] : names)
    if (v == value) return n;
  return "?";
}

constexpr std::array<std::pair<PassKind, const char*>, 2> kKinds{
    {{PassKind::kTeach, "teach"}, {PassKind::kRepeat, "repeat"}}};
constexpr std::array<std::pair<PassState, const char*>, 3> kStates{
    {{PassState::kRunning, "running"},
     {PassState::kFinished, "finished"},
     {PassState::kAborted, "aborted"}}};
constexpr std::array<std::pair<PassDirection, const char*>, 2> kDirections{
    {{PassDirection::kForward, "forward"}, {PassDirection::kReverse, "reverse"}}};

}  // namespace

std::string validationError(const ExperienceStoreConfig& config) {
  if (config.max_per_submap < 1) return "max_per_submap must be at least 1";
  return "";
}

double usefulness(const ExperienceUsage& usage) {
  return (static_cast<double>(usage.times_contributed) + 1.0) /
         (static_cast<double>(usage.times_selected) + 2.0);
}

std::optional<PassId> leastUseful(const std::vector<ExperienceInfo>& candidates) {
  const ExperienceInfo* worst = nullptr;
  for (const ExperienceInfo& e : candidates) {
    if (e.pass == kTeachPass) continue;
    if (worst == nullptr) {
      worst = &e;
      continue;
    }
    const double score = usefulness(e.usage), worst_score = usefulness(worst->usage);
    if (score < worst_score || (score == worst_score && e.pass < worst->pass)) worst = &e;
  }
  if (worst == nullptr) return std::nullopt;
  return worst->pass;
}

const char* toString(PassKind kind) { return name(kKinds, kind); }
const char* toString(PassState state) { return name(kStates, state); }
const char* toString(PassDirection direction) { return name(kDirections, direction); }

std::optional<PassKind> parsePassKind(const std::string& text) { return parse(kKinds, text); }
std::optional<PassState> parsePassState(const std::string& text) { return parse(kStates, text); }
std::optional<PassDirection> parsePassDirection(const std::string& text) {
  return parse(kDirections, text);
}

}  // namespace vtr::map
