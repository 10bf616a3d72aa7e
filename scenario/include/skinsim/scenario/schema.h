// The scenario's schema as a table: every settable key path with its type, unit, declared
// range (the visitor's own Range, the one the loader enforces) and choices, and its value
// in the scenario visited. Collected by the same visit() functions that load and print, so
// it cannot drift from them; list elements are those of the scenario given.
#pragma once

#include <string>
#include <vector>

#include "skinsim/scenario/scenario.h"
#include "skinsim/scenario/visitor.h"

namespace skinsim::scenario {

struct SchemaKey {
  std::string path;  // "arm.dynamics.gravity_m_s2", "hardware.modules[2].f0_hz"
  std::string type;  // number | integer | boolean | text | duration | numbers | texts
  std::string unit;  // "m", "Hz", ...; "s" for durations
  Range range;       // number, integer, duration (seconds), numbers (each element)
  std::vector<std::string> choices;  // text, texts (empty: any string)
  double number = 0;                // the value (number, integer, boolean 0/1, duration in seconds)
  std::string text;                 // the value (text)
  bool documentation_only = false;  // ParamVisitor::documentation_only: nothing reads it
};

// The keys of `s`, in visit order.
std::vector<SchemaKey> schema_keys(const Scenario& s);
// The sections, lists and list elements of `s` ("hardware", "world.obstacles",
// "hardware.modules[0]"), in visit order: key paths that hold keys, not values.
std::vector<std::string> schema_sections(const Scenario& s);

}  // namespace skinsim::scenario
