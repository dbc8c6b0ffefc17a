#include "base/options.h"

#include <cmath>
#include <limits>

namespace rlod {

namespace {

struct PriorityName {
  Priority value;
  const char* name;
};
constexpr PriorityName kPriorityNames[] = {{Priority::kIndex, "index"}, {Priority::kError, "error"}};

struct ModeName {
  Mode value;
  const char* name;
};
constexpr ModeName kModeNames[] = {{Mode::kAuto, "auto"}, {Mode::kPlanar, "planar"}, {Mode::kSurface, "surface"}};

Status outOfRange(const char* name, double value, double min, double max) {
  return Status::error(std::string("option '") + name + "' must be between " +
                       std::to_string(static_cast<int64_t>(min)) + " and " + std::to_string(static_cast<int64_t>(max)) +
                       ", got " + std::to_string(static_cast<int64_t>(value)));
}

}  // namespace

Status checkOptions(const Options& o) {
  constexpr int kIntMax = std::numeric_limits<int>::max();
  if (o.maxDegree < 3) return outOfRange("maxDegree", o.maxDegree, 3, kIntMax);
  if (o.maxSteps < 1) return outOfRange("maxSteps", o.maxSteps, 1, kIntMax);
  if (o.maxLevels < 1) return outOfRange("maxLevels", o.maxLevels, 1, Options::kUnlimited);
  if (!(o.roundFraction > 0 && o.roundFraction <= 1))
    return Status::error("option 'roundFraction' must be a number in (0, 1], got " + std::to_string(o.roundFraction));
  if (!(o.stopFraction >= 0 && o.stopFraction <= 1))
    return Status::error("option 'stopFraction' must be a number in [0, 1], got " + std::to_string(o.stopFraction));
  if (!(o.maxNormalTurn > 0 && o.maxNormalTurn <= 3.14159265358979323846))
    return Status::error("option 'maxNormalTurn' must be an angle in (0, pi] radians, got " +
                         std::to_string(o.maxNormalTurn));
  if (!(o.maxError > 0))
    return Status::error("option 'maxError' must be a positive number, got " + std::to_string(o.maxError));
  return Status::success();
}

const char* priorityName(Priority priority) {
  for (const PriorityName& p : kPriorityNames)
    if (p.value == priority) return p.name;
  return "?";
}

std::vector<std::string> priorityNames() {
  std::vector<std::string> names;
  for (const PriorityName& p : kPriorityNames) names.push_back(p.name);
  return names;
}

bool parsePriority(const std::string& name, Priority& out) {
  for (const PriorityName& p : kPriorityNames)
    if (name == p.name) {
      out = p.value;
      return true;
    }
  return false;
}

const char* modeName(Mode mode) {
  for (const ModeName& m : kModeNames)
    if (m.value == mode) return m.name;
  return "?";
}

std::vector<std::string> modeNames() {
  std::vector<std::string> names;
  for (const ModeName& m : kModeNames) names.push_back(m.name);
  return names;
}

bool parseMode(const std::string& name, Mode& out) {
  for (const ModeName& m : kModeNames)
    if (name == m.name) {
      out = m.value;
      return true;
    }
  return false;
}

}  // namespace rlod
