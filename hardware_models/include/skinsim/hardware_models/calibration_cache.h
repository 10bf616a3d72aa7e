// The disk cache of the receiver calibration (the lock threshold's bisection and the IC4
// gain, both from CVODE circuit runs: most of compiling the hardware when the envelope
// tables are cached). Same folder, file format and `--no-cache` switch as the envelope
// tables (table_cache.h).
//
// Key: what is cached ("lock-threshold", "out-gain"), the calibration code's version
// (kCalibrationCodeVersion), the circuit code's (envelope::kTablesCodeVersion), the SUNDIALS
// version, every receiver and module parameter bit for bit and the value's other input (the
// nominal photocurrent of the gain). The file is named by the key's hash and holds the whole
// key; a file of another key, a failed checksum or a value that is not a finite positive
// number is ignored and the value computed and written again.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "skinsim/hardware_models/hardware_params.h"

namespace skinsim::hardware_models {

// The version of the calibration code, part of every key: bump it whenever the lock
// threshold's bisection or the gain's definition changes what they return (a change of the
// circuit model or its integration bumps envelope::kTablesCodeVersion, also in the key).
inline constexpr int kCalibrationCodeVersion = 1;

// The exact key of calibration value `what` for these parameters and `input`.
std::string calibration_cache_key(const std::string& what, const ReceiverParams& p,
                                  const ModuleParams& m, double input,
                                  int code_version = kCalibrationCodeVersion);
// The file a key is cached in (empty when there is no cache folder).
std::filesystem::path calibration_cache_file(const std::string& key);

// Writes / reads one cached value (read: false when absent, damaged, of another key or not
// a finite number > 0).
bool write_calibration_file(const std::filesystem::path& file, const std::string& key,
                            double value);
bool read_calibration_file(const std::filesystem::path& file, const std::string& key,
                           double& value);

// The value under `key` from the cache, else compute() (then written to the cache). With the
// cache switched off (`--no-cache`) or no folder, always compute(), nothing read or written.
double cached_calibration(const std::string& key, const std::function<double()>& compute);

}  // namespace skinsim::hardware_models
