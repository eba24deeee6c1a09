// The export path shared by the CLI and the studio (device_export.hpp). Moved out of
// app/cli/cmd_export.cpp unchanged in behaviour so the studio builds exactly the file the CLI
// builds (docs/decisions.md D-STUDIO-CONTROL-3).

#include "exo/project/device_export.hpp"

#include <filesystem>
#include <utility>

#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/config/motorised_levels.hpp"
#include "exo/config/schema.hpp"
#include "exo/config/validate.hpp"
#include "exo/control/position_loop.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/torque/pulley.hpp"

namespace exo::project {

const std::vector<ControllerGainKey>& controllerGainKeys() {
  using G = config::ControllerGains;
  static const std::vector<ControllerGainKey> keys = {
      {"control_rate_Hz", "rate_Hz", &G::control_rate_Hz},
      {"kp_A_per_rad", "kp_A_per_rad", &G::kp_A_per_rad},
      {"ki_A_per_rad_s", "ki_A_per_rad_s", &G::ki_A_per_rad_s},
      {"kd_A_s_per_rad", "kd_A_s_per_rad", &G::kd_A_s_per_rad},
      {"velocity_ff_A_s_per_rad", "kv_A_s_per_rad", &G::velocity_ff_A_s_per_rad},
      {"acceleration_ff_A_s2_per_rad", "ka_A_s2_per_rad", &G::acceleration_ff_A_s2_per_rad},
      {"max_velocity_rad_per_s", "max_velocity_rad_s", &G::max_velocity_rad_per_s},
      {"max_acceleration_rad_per_s2", "max_acceleration_rad_s2", &G::max_acceleration_rad_per_s2},
      {"current_limit_A", "max_current_A", &G::current_limit_A},
  };
  return keys;
}

// D-STUDIO-CONTROL-2: the semi-active file carries the gains the controller preview runs.
config::ControllerGains controllerGainsOf(const control::ControllerSettings& settings) {
  const std::map<std::string, double> values = control::toMap(settings);
  config::ControllerGains g;
  for (const ControllerGainKey& k : controllerGainKeys()) {
    const double v = values.at(k.settings_key);
    if (const config::FieldNode* f =
            config::findBodyField(std::string("controller.") + k.file_key)) {
      ParamMeta m = f->param;
      m.key = std::string("controller.") + k.file_key;
      checkParam(m, v);
    }
    g.*k.member = v;
  }
  return g;
}

std::string defaultPresetName(config::DeviceKind kind) {
  return kind == config::DeviceKind::SemiActive ? std::string(config::kSemiActivePreset)
                                                : config::passivePresetName(kind);
}

namespace {
// The one table of which generator each device kind is built on (D-ONE-13 keeps it here, in the
// device file's vocabulary).
constexpr std::pair<const char*, config::DeviceKind> kDeviceKinds[] = {
    {"motorised", config::DeviceKind::SemiActive},
    {"pulley", config::DeviceKind::PassivePulley},
    {"spring_cam", config::DeviceKind::PassiveSpringCam},
};
}  // namespace

std::optional<config::DeviceKind> deviceKindForMechanism(const std::string& mechanism_id) {
  for (const auto& [id, kind] : kDeviceKinds)
    if (mechanism_id == id) return kind;
  return std::nullopt;
}

std::string mechanismForDeviceKind(config::DeviceKind kind) {
  for (const auto& [id, k] : kDeviceKinds)
    if (k == kind) return id;
  throw InputError("device.kind", "no generator builds the device kind " + config::toString(kind));
}

ExportInputs exportInputsFromPreset(config::DeviceKind kind, const torque::Preset& preset) {
  ExportInputs in;
  in.kind = kind;
  if (kind == config::DeviceKind::SemiActive) {
    if (deviceKindForMechanism(preset.mechanism) != config::DeviceKind::SemiActive)
      throw InputError("preset", preset.origin + ": mechanism '" + preset.mechanism +
                                     "' does not fit the semi-active device (expected '" +
                                     mechanismForDeviceKind(kind) + "')");
    in.model = preset.params;
    in.semi.limits = config::semiActiveLimitsOf(in.model);
  } else {
    in.passive = config::passiveInputsFromPreset(kind, preset);
  }
  in.identity().kind = kind;
  return in;
}

BuiltConfig buildDeviceConfig(ExportInputs in, const Wearer& wearer, const RailSetting& rail,
                              bool spring_limit_given, const std::string& studio_version) {
  BuiltConfig out;
  if (in.kind == config::DeviceKind::SemiActive) {
    if (!rail.task_rad && !rail.beta_rad) {
      const ParamMeta& task = loadCaseParams()[load_case_param::kTaskAngle];
      const ParamMeta& beta = torque::MotorisedMechanism().params()[torque::motorised_param::kBeta];
      const auto range = [](const ParamMeta& m) {
        return formatNumber(displayMin(m)) + " to " + formatNumber(displayMax(m)) + " " +
               m.unit.symbol;
      };
      throw InputError("task_or_beta", "the semi-active device needs the task angle (" +
                                           range(task) + ") or the rail angle beta (" +
                                           range(beta) + ")");
    }
    in.semi.wearer = wearer.spec;
    in.semi.mechanism = config::mechanismRecordOf(in.model);
    // An unstable sampled loop is refused, as the preview refuses to run it (D-STUDIO-CONTROL-1).
    const control::StabilityReport st =
        control::calcLoopStability(in.controller.drive, in.controller.loop);
    if (!st.stable)
      throw InputError("controller",
                       "the controller gains make the position loop unstable: " + st.summary);
    in.semi.controller = controllerGainsOf(in.controller);
    // The spring's safe extension follows model.travel_max unless the limit itself was set.
    if (!spring_limit_given)
      in.semi.limits.max_spring_extension_m =
          config::semiActiveLimitsOf(in.model).max_spring_extension_m;
    double beta = 0.0;
    if (rail.task_rad) {
      checkParam(loadCaseParams()[load_case_param::kTaskAngle], *rail.task_rad, "Task angle",
                 "task_deg");
      in.semi.task_angle_rad = *rail.task_rad;
    }
    if (rail.task_rad && !rail.beta_rad) {
      beta = config::calcBetaForTask(wearer, *rail.task_rad, in.model, in.semi.target).beta_rad;
    } else {
      checkParam(torque::MotorisedMechanism().params()[torque::motorised_param::kBeta],
                 *rail.beta_rad, "Rail angle", "beta_deg");
      beta = *rail.beta_rad;
    }
    out.levels = config::calcMotorisedLevelTable(wearer, beta, in.model, in.semi.target);
    out.config = config::makeSemiActiveConfig(in.semi, *out.levels, studio_version);
    return out;
  }
  if (rail.task_rad)
    throw InputError("task_deg", "the task angle applies to the semi-active device only");
  if (rail.beta_rad) {
    if (in.kind != config::DeviceKind::PassivePulley)
      throw InputError("beta_deg",
                       "the rail angle beta applies to the semi-active and pulley devices");
    checkParam(torque::PulleyMechanism().params()[torque::pulley_param::kBeta], *rail.beta_rad,
               "Rail angle", "beta_deg");
    in.passive.settings.beta_rad = *rail.beta_rad;
    in.passive.settings.beta_slot = config::betaSlotForBeta(*rail.beta_rad);  // D-CONFIG-7
  }
  in.passive.wearer = wearer.spec;
  out.config = config::makePassiveConfig(in.passive, studio_version);
  return out;
}

config::ReadResult exportAndVerify(const std::string& path, const config::DeviceConfig& config,
                                   const config::SecretKey& secret) {
  config::exportConfigFile(path, config,
                           secret);  // validates first: UnsafeConfigError, nothing written
  return readBackAsDevice(path, config::publicKeyOf(secret));  // with our own public key
}

config::ReadResult readBackAsDevice(const std::string& path, const config::PublicKey& key) {
  config::ReadOptions back;
  back.public_key = &key;
  config::ReadResult check = config::readConfigFile(path, back);
  if (!check.ok())
    throw std::runtime_error(
        "the written file does not read back: " +
        (check.messages.empty() ? toString(check.status) : check.messages.front()));
  return check;
}

StudioKey loadOrCreateKeyPair(const config::KeyPaths& paths) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool have_secret = fs::exists(paths.secret_path, ec);
  const bool have_public = fs::exists(paths.public_path, ec);
  StudioKey k;
  k.paths = paths;
  if (!have_secret && !have_public) {
    const config::KeyPair pair = config::generateKeyPair();
    config::writeKeyPair(paths, pair, false);  // secret key created 0600 before any byte is written
    k.created = true;
  } else if (have_secret != have_public) {
    throw InputError("key",
                     "the key pair in " + paths.dir + " is incomplete (" +
                         (have_secret ? paths.public_path : paths.secret_path) +
                         " is missing); restore it or remove the other file to create a new pair");
  }
  k.secret = config::loadSecretKey(paths.secret_path);
  k.public_key = config::publicKeyOf(k.secret);
  return k;
}

}  // namespace exo::project
