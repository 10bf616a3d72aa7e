// The receiver calibration run by `validate` (calibration_check.h).
#include "skinsim/simulation/calibration_check.h"

#include <yaml-cpp/yaml.h>

#include <exception>

#include "skinsim/core/error.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/optics_calibration.h"

namespace skinsim::simulation {
namespace {

bool calibration_key(const std::string& path) {
  return path.rfind("hardware.receiver", 0) == 0 || path.rfind("hardware.optics", 0) == 0 ||
         path.rfind("hardware=", 0) == 0;
}

// Where the file sets its first receiver or optics key ("hardware.receiver.beta_r" at the
// key's line and column), or nothing.
std::optional<scenario::Diagnostic> first_key_in_file(const std::string& file) {
  try {
    const YAML::Node root = YAML::LoadFile(file);
    const YAML::Node hw = root.IsMap() ? root["hardware"] : YAML::Node();
    if (!hw.IsMap()) return std::nullopt;
    for (auto section = hw.begin(); section != hw.end(); ++section) {
      const std::string name = section->first.as<std::string>("");
      if (name != "receiver" && name != "optics") continue;
      scenario::Diagnostic d{file, section->first.Mark().line + 1, section->first.Mark().column + 1,
                             "hardware." + name, ""};
      if (section->second.IsMap() && section->second.begin() != section->second.end()) {
        const YAML::Node key = section->second.begin()->first;
        d.key_path += "." + key.as<std::string>("");
        d.line = key.Mark().line + 1;
        d.col = key.Mark().column + 1;
      }
      return d;
    }
  } catch (const std::exception&) {
    // the loader read this file already; a surprise here only loses the position
  }
  return std::nullopt;
}

}  // namespace

std::optional<scenario::Diagnostic> check_calibration(const std::string& file,
                                                      const std::vector<std::string>& sets,
                                                      const scenario::Scenario& s) {
  std::optional<scenario::Diagnostic> at;
  for (auto it = sets.rbegin(); it != sets.rend() && !at; ++it)
    if (calibration_key(*it))
      at = scenario::Diagnostic{"--set " + *it, 0, 0, it->substr(0, it->find('=')), ""};
  if (!at) at = first_key_in_file(file);
  if (!at || s.hardware.modules.empty()) return std::nullopt;
  try {
    const hardware_models::Optics optics(s.hardware.optics, s.hardware.layout, s.sim.seed);
    (void)hardware_models::calibrate_optical_scale(s.hardware, s.hardware.modules.front(), optics);
  } catch (const NumericalError& e) {
    at->message =
        at->key_path + ": the receiver cannot be calibrated with these values (" + e.what() + ")";
    return at;
  } catch (const InputError& e) {
    at->message =
        at->key_path + ": the receiver cannot be calibrated with these values (" + e.what() + ")";
    return at;
  }
  return std::nullopt;
}

}  // namespace skinsim::simulation
