// The controllers and plants a scenario can name (--controller, --plant):
// registered, not switched. Each is one entry with its name, its help and
// its traits; the option table's choices, the checks between options, the
// traction default and the runner read these entries, so a new controller is
// its core header (config and law, include/wmr/) plus one registration entry
// in src/wmr/tools/registry.cpp, and a new plant its header plus one
// descriptor in src/wmr/tools/scenario_loop.hpp and its name in the plant list
// (registry.cpp). The core gains nothing: no
// static constructor, virtual call or type erasure (a registration is a
// function pointer to a template instance, here in the tools layer).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "wmr/asmc.hpp"
#include "wmr/field.hpp"
#include "wmr/simulator.hpp"
#include "wmr/tools/scenario.hpp"

namespace wmr {
namespace tools {

class RowSink;

/// What a controller is, as the tools need to know it.
struct ControllerTraits {
  bool estimates_f = false;   ///< estimates f of eq. (23): fhat1, fhat2 are its estimate
  bool has_networks = false;  ///< SRWNN weights: --init, --seed, --gamma, --sigma, --product-nodes act on it
  bool float_capable = true;  ///< runs with --scalar float
  bool paper_law = false;     ///< the paper's law alone: no supervisor and no traction control, ever
  bool uses_gain_k = true;    ///< --gain-k sets its K (backstepping: Kanayama gains of its own)
  /// Its gains: the option rows (with a tuning range, options.hpp) wmr_tune tunes by default.
  std::vector<const char*> gains;
  /// Gains it reads that wmr_tune tunes only when `--tune` names them (asmc's integral surface,
  /// --gain-ki: a departure from the paper, docs/MODEL.md 18).
  std::vector<const char*> opt_in_gains;
  /// Whether it reads this option row, of those some law owns (law_options()): its gains and
  /// opt-in gains, --gain-k when uses_gain_k, the networks' options when has_networks. Every
  /// other option (lambda included: it sets the logged s of every controller) is read by all.
  bool reads(std::string_view option) const noexcept;
  /// Its own defaults where they differ from the option table's (Scenario{}'s): its
  /// settings tuned by wmr_tune for the Table 1 robot (scripts/contest.sh, docs/CONTEST.md),
  /// as (option, value) with a vector's components separated by spaces. The front end
  /// applies them to every option not given (prepare.cpp, apply_preset), before the
  /// robot fit scales them to another robot; --preset paper keeps the paper's instead.
  std::vector<std::pair<const char*, const char*>> defaults;
};

/// One closed-loop run of a scenario with this controller (csv and rows may be null), or why it cannot run.
using RunFn = Result<ScenarioResult> (*)(const Scenario&, io::CsvWriter*, RowSink*, StopFn);

/// A gain a law's config declares (visit_gains, field.hpp) with its default:
/// what a default-constructed config holds (default_value: the first component;
/// defaults: each of its `size` components, at most LawGains::kWidth).
struct DeclaredGain {
  FieldSpec spec;
  double default_value;
  int size = 1;
  std::array<double, LawGains::kWidth> defaults{};
};

struct ControllerEntry {
  const char* name;         ///< the --controller choice
  const char* help;         ///< one line for --help and docs/CLI.md
  ControllerTraits traits;  ///< its gains list ends with the declared ones
  RunFn run_double;
  RunFn run_float;                     ///< null unless traits.float_capable
  std::vector<DeclaredGain> declared;  ///< the gains its config declares, in their order
};

/// One law gain as the option table has it: a field some registered
/// controllers' configs declare, the same in each (a test checks), with the
/// names of those controllers and its help as --help shows it
/// ("backstepping, pure-pursuit: ... (1/s, 0 < k <= 1e+06)").
struct LawGain {
  FieldSpec spec;
  double default_value;
  int size = 1;  ///< its count of numbers (K: 2, the input scales: 4)
  std::array<double, LawGains::kWidth> defaults{};
  std::vector<const char*> controllers;  ///< empty: every controller's (the tracking output's Lambda)
  std::string help;
};

/// Every law gain, a slot each (Scenario::gains): first the tracking output's
/// (TrackingConfig::visit_fields, every controller's), then in the registry's order of
/// controllers and of their declarations; a name declared twice is one slot.
const std::vector<LawGain>& law_gains();
/// The slot of the law gain named `name`, or -1.
int law_gain_slot(std::string_view name) noexcept;

/// What a plant is, as the tools need to know it.
struct PlantTraits {
  bool friction_slip = false;  ///< the slip comes from friction: --slip / --slip-scale do not apply, traction auto on
  bool double_only = false;    ///< refuses --scalar float
  bool reports_loads = false;  ///< normal loads (load_* columns, min_normal_load)
  bool reports_pitch = false;  ///< the platform's pitch (max_abs_pitch)
  bool needs_I_W = false;      ///< needs a wheel spin inertia I_W > 0 (wheel slip dynamics)
  bool timestep = false;       ///< has a step of its own inside a control period (--mujoco-timestep)
};

struct PlantEntry {
  const char* name;  ///< the --plant choice
  const char* help;
  PlantTraits traits;
  bool available;       ///< built into this build
  const char* missing;  ///< when not available: what to install ("" otherwise)
};

/// Every registered controller, in the order of --controller's choices.
const std::vector<ControllerEntry>& controllers();
/// Every registered plant (also those this build left out: available false).
const std::vector<PlantEntry>& plants();

/// The entry named `name`, or null.
const ControllerEntry* find_controller(std::string_view name);
/// The options that only some laws read: every controller's gains and opt-in gains, --gain-k,
/// the networks' options (ControllerTraits::reads answers for each); lambda is not among them.
const std::vector<std::string>& law_options();
const PlantEntry* find_plant(std::string_view name);

/// The traits of the scenario's controller and plant (a name that is not
/// registered: the default traits; options::validate refuses such names).
const ControllerTraits& controller_traits(std::string_view name);
const PlantTraits& plant_traits(std::string_view name);

/// What a front end that steps the controller and the plant itself needs
/// (Python's wmr.Asmc, wmr.Plant), built from a prepared scenario exactly as
/// the runner builds them: the ASMC's config of s.controller (asmc, asmc-paper,
/// asmc-linear: supervisor and wavelets from the name) and the paper's plant.
AsmcConfig<double> asmc_config(const Scenario& s);
SlippingSimulator<double> paper_plant(const Scenario& s);

/// The names, for the option table's choices.
std::vector<const char*> controller_names();
std::vector<const char*> plant_names();

}  // namespace tools
}  // namespace wmr
