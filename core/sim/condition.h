// The environment a run happens in (paper Sec. III-B): a small, combinable spec such as
// "flat", "friction=0.1", "mass=0.5", "slope=20", "rough", "rough:7", "roughness=0.5", "noise", or
// "friction=0.3,slope=10", "sensor_noise=1", and the disturbances "push=5@20",
// "push=10@20:left", "obstacle=0.02@0.3" (combinable: "rough,push=5@20"). Parsed once; the
// terrain and the simulation read the fields.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace sg {

struct Condition {
  double friction_scale = 1.0;              // multiplies the reference Coulomb friction
  double mass_scale = 1.0;                  // multiplies every link's mass (and inertia)
  double slope_deg = 0.0;                   // ascending along +x, the crawl direction
  bool rough = false;                       // the paper's tile field
  std::optional<std::uint64_t> rough_seed;  // fixed terrain; unset: the run's seed
  // "roughness=S" (implies rough): the recipe's random amplitudes, its tiles' translations
  // and tilts, times S; 0 lays the tiles on their grid, level (a flat floor 7 cm up), 1 is
  // the paper's recipe. The severity curves of the robustness study (docs/robustness.md).
  double rough_scale = 1.0;
  bool servo_noise = false;  // Gaussian noise eta(v) on servo targets (Sec. III-C)

  // Real sensors (issue 16, item 3; docs/simulation.md "Sensor noise"). "sensor_noise=S": the
  // encoders read like a 4096-step servo's (kEncoderSteps, sensor_readout.h) and every reading
  // gets Gaussian noise of S times the robot's stated sigma (SensorModel::encoder_sigma,
  // fsr_sigma), in place of the robot file's noise switch. S = 0 is quantisation alone. Unset:
  // the readings are as before (exact angles; noise only when the robot file enables it).
  std::optional<double> sensor_noise;
  // Disturbances (issue 16, item 2: recovery time and damage; docs/simulation.md
  // "Disturbances"). A push: "push=F@T[:DIR]", F newtons on the torso (root link) for
  // kPushSeconds from motion time T, horizontal in the world: back = -x (against the crawl),
  // left = +y, right = -y (the robot's left while it crawls along +x).
  enum class PushDirection { Back, Left, Right };
  struct Push {
    double force_n = 0;
    double start_s = 0;  // motion time (after settling)
    PushDirection direction = PushDirection::Back;
    bool operator==(const Push&) const = default;
  };
  static constexpr double kPushSeconds = 0.1;
  std::optional<Push> push;
  // A bar across the path: "obstacle=H@X", a static box H metres high, kObstacleDepth deep
  // along x and kObstacleWidth wide along y, standing on the ground plane (tilted with a
  // slope), its near face X metres ahead of the start centre of mass along the plane's +x.
  struct Obstacle {
    double height_m = 0;
    double distance_m = 0;
    bool operator==(const Obstacle&) const = default;
  };
  static constexpr double kObstacleDepth = 0.05;  // m
  static constexpr double kObstacleWidth = 4.0;   // m
  std::optional<Obstacle> obstacle;

  // Throws InputError(label, 0, reason) on an unknown key or a value out of range.
  static Condition parse(std::string_view spec, const std::string& label = "--condition");
  // Canonical spec: "flat" or the keys that differ from flat, in a fixed order.
  std::string to_string() const;
  bool operator==(const Condition&) const = default;
};

const char* to_string(Condition::PushDirection direction);  // "back", "left", "right"

// `spec` with one more item (the app's "add" buttons: a push or a bar on top of the condition
// set): an item of the same key is replaced, "flat" dropped, the rest kept in order, e.g.
// ("slope=10,push=5@20", "push=20@5:left") -> "slope=10,push=20@5:left". Text only: the
// result is parsed where it is used.
std::string with_condition_item(std::string_view spec, std::string_view item);

}  // namespace sg
