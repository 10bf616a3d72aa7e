// Receiver parameter checks, fidelity names, the comparator threshold and the factory.
#include <cmath>
#include <numbers>
#include <string>

#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"
#include "skinsim/hardware_models/envelope_model.h"
#include "skinsim/hardware_models/envelope_tables.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_circuit.h"
#include "skinsim/hardware_models/receiver_model.h"

namespace skinsim::hardware_models {
namespace {

// Invariants of the schema's ranges (keys_hardware.cpp).
void require_positive(double value, const char* name) {
  SKINSIM_INVARIANT(value > 0.0 && std::isfinite(value),
                    std::string("receiver.") + name + " > 0 and finite");
}

void require_non_negative(double value, const char* name) {
  SKINSIM_INVARIANT(value >= 0.0 && std::isfinite(value),
                    std::string("receiver.") + name + " >= 0 and finite");
}

}  // namespace

Fidelity parse_fidelity(const std::string& name) {
  if (const auto f = value_of(kFidelityNames, name)) return *f;
  throw InputError("receiver: fidelity must be 'circuit' or 'envelope', got '" + name + "'");
}

const char* fidelity_name(Fidelity f) { return name_of(kFidelityNames, f).data(); }

void validate_receiver_params(const ReceiverParams& p, const ModuleParams& m) {
  require_positive(p.is_a, "is_a");
  require_positive(p.beta_f, "beta_f");
  require_positive(p.beta_r, "beta_r");
  require_positive(p.cje_f, "cje_f");
  require_positive(p.cjc_f, "cjc_f");
  require_non_negative(p.dark_current_a, "dark_current_a");
  require_positive(p.vcc_v, "vcc_v");
  require_positive(p.thermal_voltage_v, "thermal_voltage_v");
  require_positive(p.load_ohm, "load_ohm");
  require_positive(p.highpass_hz, "highpass_hz");
  require_positive(p.amp_gain, "amp_gain");
  require_positive(p.amp_pole_hz, "amp_pole_hz");
  require_positive(p.amp_rail_v, "amp_rail_v");
  require_positive(p.limiter_v, "limiter_v");
  require_non_negative(p.kv_per_v, "kv_per_v");
  require_positive(p.vco_clamp, "vco_clamp");
  SKINSIM_INVARIANT(p.vco_clamp < 1.0, "receiver.vco_clamp < 1");
  require_positive(p.pulse_width_s, "pulse_width_s");
  require_non_negative(p.led_current_a, "led_current_a");
  require_positive(p.gm_a_v, "gm_a_v");
  require_positive(p.r2_ohm, "r2_ohm");
  require_positive(p.c2_f, "c2_f");
  require_positive(p.r3_ohm, "r3_ohm");
  require_positive(p.c3_f, "c3_f");
  require_positive(p.out_corner_hz, "out_corner_hz");
  SKINSIM_INVARIANT(p.out_order == 1 || p.out_order == 2, "receiver.out_order 1 or 2");
  require_non_negative(p.out_gain, "out_gain");
  SKINSIM_INVARIANT(p.out_max_v > p.out_min_v, "receiver.out_max_v > out_min_v");
  SKINSIM_INVARIANT(p.digital_hysteresis >= 0.0 && p.digital_hysteresis < 1.0,
                    "receiver.digital_hysteresis in [0, 1)");
  require_positive(p.lock_input_vrms, "lock_input_vrms");
  require_non_negative(p.nominal_photocurrent_a, "nominal_photocurrent_a");
  require_non_negative(p.calibration_ambient_a, "calibration_ambient_a");
  require_positive(p.rel_tol, "rel_tol");
  require_positive(p.abs_tol, "abs_tol");
  require_positive(m.f0_hz, "module f0_hz");
  const double fastest_period_s = 1.0 / (m.f0_hz * (1.0 + p.vco_clamp));
  SKINSIM_INVARIANT(p.pulse_width_s < fastest_period_s,
                    "receiver.pulse_width_s below the module's fastest VCO period");
  SKINSIM_INVARIANT(std::isfinite(m.phase0), "module phase0 finite");
}

double digital_threshold_v(const ReceiverParams& p) {
  return p.r3_ohm * p.gm_a_v * (2.0 * std::numbers::sqrt2 / std::numbers::pi) * p.lock_input_vrms;
}

ReceiverModel compile_receiver(const ReceiverParams& params, const ModuleParams& module,
                               Fidelity fidelity, double max_ambient_a, double max_pulse_a) {
  validate_receiver_params(params, module);
  ReceiverModel m{with_calibrated_gain(params, module), module, fidelity, nullptr};
  m.tables = envelope::load_tables(m.params, module, max_ambient_a, max_pulse_a);
  return m;
}

std::unique_ptr<Receiver> make_receiver(const ReceiverModel& model, const ReceiverInput& initial) {
  if (model.fidelity == Fidelity::kCircuit)
    return std::make_unique<CircuitReceiver>(model.params, model.module, initial, model.tables);
  auto rx = envelope::make_envelope_receiver(model.params, model.module, model.tables);
  rx->set_input(initial);
  return rx;
}

double settled_analog_out_v(const ReceiverModel& model, const ReceiverInput& input) {
  if (model.fidelity != Fidelity::kCircuit)
    return make_receiver(model, input)->settled_analog_out_v();
  // CircuitReceiver::settled_analog_out_v: the tables' settled v1 at the input's pulse and
  // DC ambient through IC4.
  const auto tables =
      model.tables ? model.tables : envelope::load_tables(model.params, model.module);
  return envelope::settled_analog_out_v(*tables, model.params, input.pulse_photocurrent_a,
                                        input.ambient_a);
}

std::unique_ptr<Receiver> make_receiver(const ReceiverParams& params, const ModuleParams& module,
                                        Fidelity fidelity, const ReceiverInput& initial) {
  validate_receiver_params(params, module);
  ReceiverModel m{with_calibrated_gain(params, module), module, fidelity, nullptr};
  // Tables that reach the initial input (a bench's own light).
  if (fidelity == Fidelity::kEnvelope)
    m.tables = envelope::load_tables(m.params, module,
                                     initial.ambient_a + std::abs(initial.ambient_ripple_a),
                                     initial.pulse_photocurrent_a);
  return make_receiver(m, initial);
}

}  // namespace skinsim::hardware_models
