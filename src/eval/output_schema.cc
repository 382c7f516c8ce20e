#include "eval/output_schema.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/config.h"
#include "eval/train_log.h"
#include "planners/registry.h"

namespace swarmnav {
namespace {

std::vector<OutputField> SchemaMembers() {
  return {{"schema", "", "the schema id of this file"}, {"schema_version", "", "its version (fields change only with a new version)"}};
}

// train.csv's columns are declared with the writer of its rows (eval/train_log.h).
std::vector<OutputField> TrainFields() {
  std::vector<OutputField> f;
  for (const TrainColumn& c : TrainColumns()) f.push_back({c.name, c.unit, c.doc});
  return f;
}

std::vector<OutputField> EvalFields() {
  std::vector<OutputField> f = SchemaMembers();
  const std::vector<OutputField> rest = {
      {"method", "", JoinNames(PlannerNames())},
      {"layout", "", "circle, random or corridor"},
      {"map", "m", "arena side L"},
      {"robots", "", "robots per trial"},
      {"obstacles", "", "dynamic obstacles per trial"},
      {"static_obstacles", "", "static obstacles per trial"},
      {"start_jitter", "m", "random offset of the circle's start positions (0: the exact circle)"},
      {"trials", "", "trials run"},
      {"seed", "", "base seed (trial k uses seed + k)"},
      {"success_rate", "", "share of trials in which every robot arrived without any collision"},
      {"collision_rate", "", "share of trials with a collision"},
      {"timeout_rate", "", "share of trials that ran out of time without a collision"},
      {"avg_speed", "m/s", "mean speed of the robots that arrived (null: none did)"},
      {"avg_distance", "m", "mean path length of the robots that arrived (null: none did)"},
      {"avg_compute_ms", "ms", "planner time per step, all robots"},
      {"compute_us_per_robot", "us", "planner time per robot and step"},
      {"min_separation", "m", "smallest clearance (centre distance minus radii) between a robot and another robot or obstacle, arrived robots included (< 0 without a collision: a walker over a parked robot)"},
      {"robot_collision_rate", "", "share of robots (over all trials) that collided"},
      {"robot_arrival_rate", "", "share of robots (over all trials) that arrived"},
      {"failures.robot", "", "failed trials whose first collision was robot-robot"},
      {"failures.dynamic_obstacle", "", "... robot-dynamic obstacle"},
      {"failures.static_obstacle", "", "... robot-static obstacle"},
      {"failures.timeout", "", "failed trials without a collision (time limit)"},
      {"config.source", "", "the configuration file (or \"defaults\")"},
      {"config.table_i.R_c", "m", "Table I: virtual radius"},
      {"config.table_i.R_goal", "m", "Table I: goal radius"},
      {"config.table_i.r_max", "m", "Table I: sensing range"},
      {"config.table_i.m", "", "Table I: neighbours observed"},
      {"config.table_i.v_min", "m/s", "Table I: eq. (6) lower velocity bound"},
      {"config.table_i.v_max", "m/s", "Table I: eq. (6) upper velocity bound"},
      {"config.table_i.D", "m", "Table I: goal-region amplification distance"},
      {"config.world.dt", "s", "world step"},
      {"config.world.robot_radius", "m", "robot radius"},
      {"config.world.obstacle_radius", "m", "dynamic obstacle radius"},
      {"config.world.obstacle_speed_max", "m/s", "dynamic obstacle speed"},
      {"config.world.obstacle_speed_min", "m/s", "dynamic obstacle speed, lower end (present when not 0.1)", true},
      {"config.world.sensing_noise", "m", "std. dev. of sensed positions (present when > 0)", true},
      {"config.world.time_limit_factor", "", "time limit = factor x straight-line time at v_max + slack"},
      {"per_trial[].seed", "", "the trial's seed"},
      {"per_trial[].status", "", "success, collision or timeout"},
      {"per_trial[].failure", "", "\"\" or the first failure: robot, dynamic_obstacle, static_obstacle, timeout"},
      {"per_trial[].time", "s", "simulated time at the end"},
      {"per_trial[].arrived", "", "robots that arrived"},
      {"per_trial[].collided", "", "robots that collided"},
      {"per_trial[].avg_speed", "m/s", "mean speed of its arrived robots"},
      {"per_trial[].avg_distance", "m", "mean path length of its arrived robots"},
      {"per_trial[].min_separation", "m", "its smallest clearance, as min_separation"},
      {"per_trial[].collisions[].robot", "", "index of the robot that collided"},
      {"per_trial[].collisions[].hit", "", "robot, dynamic_obstacle or static_obstacle"},
      {"per_trial[].collisions[].other", "", "index of what it hit"},
      {"per_trial[].collisions[].x", "m", "where"},
      {"per_trial[].collisions[].y", "m", ""},
      {"per_trial[].collisions[].speed", "m/s", "the robot's speed then"},
      {"per_trial[].collisions[].depth", "m", "overlap depth"},
      {"per_trial[].collisions[].rank_before", "", "rank of the hit object among the robot's neighbours one step before (-1: not observed)"},
  };
  f.insert(f.end(), rest.begin(), rest.end());
  return f;
}

// A table's JSON: the schema members and its results, each a swarmnav.eval object.
std::vector<OutputField> TableFields() {
  std::vector<OutputField> f = SchemaMembers();
  for (const OutputField& e : EvalFields()) f.push_back({"results[]." + e.path, e.unit, e.doc, e.optional});
  return f;
}

std::vector<OutputField> GapFields() {
  std::vector<OutputField> f = SchemaMembers();
  const std::vector<OutputField> head = {
      {"command", "", "the command that wrote the file"},
      {"options.seeds", "", "seeds per scene"},
      {"options.first_seed", "", "the first seed"},
      {"options.planner", "", "planner for both worlds (\"\": each scene's)"},
      {"options.policy", "", "policy file (\"\": each scene's)"},
      {"options.extra", "", "plugin options of the MuJoCo runs (the hand-written layers' switches, ...)"},
      {"options.truth_neighbors", "", "MuJoCo planner given the true objects instead of LiDAR tracks"},
      {"options.holonomic", "", "2-D robots holonomic instead of the car's kinematic bicycle"},
      {"options.seconds", "s", "run length (0: each scene's time limit)"},
      {"runs[].scene", "", "scene file stem"},
      {"runs[].seed", "", "run seed (the same in both worlds)"}};
  f.insert(f.end(), head.begin(), head.end());
  auto world = [&](const std::string& prefix, bool per_run) {
    if (per_run) {
      f.push_back({prefix + "success", "", "every car arrived, none collided"});
      f.push_back({prefix + "cars", "", "cars"});
      f.push_back({prefix + "arrived", "", "cars that arrived"});
      f.push_back({prefix + "collided", "", "cars with a collision (2-D: it stops there)"});
    } else {
      f.push_back({prefix + "success_rate", "", "share of runs with every car arrived and none collided"});
      f.push_back({prefix + "collided_cars", "", "cars with a collision per run"});
    }
    f.push_back({prefix + "arrival_time", "s", "mean arrival time of the cars that arrived (null: none)"});
    f.push_back({prefix + "path_length", "m", "their mean path length (null: none)"});
    f.push_back({prefix + "avg_speed", "m/s", "their mean path length / arrival time (null: none)"});
    f.push_back({prefix + "min_separation", "m", "smallest car-car centre distance (null: one car)"});
  };
  auto mujoco_only = [&](const std::string& prefix) {
    f.push_back({prefix + "velocity_tracking_error", "m/s", "MuJoCo: mean |commanded - achieved velocity| of driving cars"});
    f.push_back({prefix + "perception_position_error", "m",
                 "MuJoCo: mean distance of a car's nearest track to a true mover within 3 m, matched within 0.3 m"});
    f.push_back({prefix + "perception_velocity_error", "m/s", "MuJoCo: mean |track velocity - true velocity| of those"});
    f.push_back({prefix + "perception_miss_rate", "", "MuJoCo: share of true movers within 3 m with no track within 0.3 m"});
  };
  world("runs[].two_d.", true);
  world("runs[].mujoco.", true);
  mujoco_only("runs[].");
  f.push_back({"runs[].localization_latency", "s", "swarmnav/localization/latency"});
  f.push_back({"runs[].control_period", "s", "1 / swarmnav/control_rate"});
  f.push_back({"scenes[].scene", "", "scene file stem"});
  f.push_back({"scenes[].runs", "", "runs (seeds)"});
  world("scenes[].two_d.", false);
  world("scenes[].mujoco.", false);
  mujoco_only("scenes[].");
  return f;
}

std::vector<OutputField> Table2CsvFields() {
  return {{"map_m", "m", "arena side L"},
          {"robots", "", "robots"},
          {"obstacles", "", "dynamic obstacles"},
          {"metric", "", "success_rate, avg_speed, avg_distance or avg_compute_ms"},
          {"method", "", "the method"},
          {"ours", "", "our value (unit of the metric: -, m/s, m, ms)"},
          {"paper", "", "the paper's value (empty where the paper has none)"}};
}

std::vector<OutputField> GeneralisationCsvFields() {
  return {{"row", "", "the row's name (--rows file)"},
          {"method", "", "the method"},
          {"success_rate", "", "share of trials with every robot at its goal and no collision"},
          {"collision_rate", "", "share of trials ended by a collision"},
          {"timeout_rate", "", "share of trials ended by the time limit"},
          {"avg_speed", "m/s", "mean speed over successful trials (empty: none)"}};
}

std::vector<OutputField> EvalTraceCsvFields() {
  return {{"time", "s", "simulated time"},
          {"agent", "", "robot<i> or obstacle<j>"},
          {"kind", "", "robot or obstacle"},
          {"x", "m", "position"},
          {"y", "m", ""},
          {"vx", "m/s", "velocity (robots)"},
          {"vy", "m/s", ""},
          {"goal_x", "m", "goal (robots)"},
          {"goal_y", "m", ""},
          {"radius", "m", "(empty: the world's radius)"}};
}

std::vector<OutputField> RolloutTableCsvFields() {
  return {{"scene", "", "scene file stem"},
          {"seed", "", "run seed"},
          {"success", "", "1: every car at its goal with no collision"},
          {"collisions", "", "collision events"},
          {"arrived", "", "cars that arrived"},
          {"agents", "", "cars"},
          {"last_arrival_s", "s", "arrival time of the last car (-1: not all arrived)"},
          {"min_separation_m", "m", "smallest car-car centre distance"},
          {"compute_ms_mean", "ms", "brain time per control step"},
          {"safety_interventions", "", "control steps (all cars) in which a SafetyFilter adjusted, braked or recovered"}};
}

std::vector<OutputField> TrajectoriesCsvFields() {
  return {{"time", "s", "simulated time"},
          {"agent", "", "car prefix or pedestrian name"},
          {"x", "m", "position"},
          {"y", "m", ""},
          {"heading", "rad", "yaw"},
          {"cmd_vx", "m/s", "the planner's velocity command (after the onboard stages; 0 for pedestrians)"},
          {"cmd_vy", "m/s", ""},
          {"vx", "m/s", "measured velocity"},
          {"vy", "m/s", ""},
          {"speed", "m/s", "commanded speed of the rear axle (pedestrians: walking speed)"},
          {"steering", "rad", "commanded bicycle-model steering angle"},
          {"kind", "", "car or pedestrian"},
          {"safety", "", "what the safety filter did: pass, adjusted, braking, recovering (empty for pedestrians)"}};
}

std::vector<OutputField> EventsCsvFields() {
  return {{"time", "s", "simulated time"},
          {"agent", "", "car prefix"},
          {"event", "", "goal_reached, collision, ..."},
          {"other", "", "what it collided with (empty otherwise)"}};
}

std::vector<OutputField> GeneralisationFields() {
  std::vector<OutputField> f = TableFields();
  f.push_back({"results[].row", "", "the row's name (--rows file)"});
  return f;
}

std::vector<OutputField> RolloutMetricsFields() {
  std::vector<OutputField> f = SchemaMembers();
  const std::vector<OutputField> rest = {
      {"scene", "", "the scene file"},
      {"planner", "", "what the cars ran"},
      {"mujoco_version", "", "the MuJoCo library that ran it (mj_versionString)"},
      {"seed", "", "run seed"},
      {"success", "", "every car at its goal, no collision, healthy simulation"},
      {"collisions", "", "collision events (car-car, car-obstacle, car-pedestrian)"},
      {"time_limit", "s", "the run's limit"},
      {"sim_time", "s", "simulated time"},
      {"wall_time", "s", "wall time of the run"},
      {"real_time_factor", "", "sim_time / wall_time"},
      {"min_separation", "m", "smallest car-car centre distance (null: one car)"},
      {"min_pedestrian_separation", "m", "smallest car-pedestrian centre distance (null: none)"},
      {"compute_time_per_control_step_ms.mean", "ms", "brain (perception, planner, controller) time per control step"},
      {"compute_time_per_control_step_ms.max", "ms", "its maximum"},
      {"control_steps", "", "control steps run"},
      {"health", "", "ok, or why the simulation was unhealthy (contact buffer full, NaN, reset)"},
      {"threads", "", "threads for each control step's per-car work (LiDAR rays, perception, control); wall times only"},
      {"profile.wall_s", "s", "the stepping loop's wall time (= wall_time); the parts below add up to it"},
      {"profile.physics_s", "s", "mj_step1 + mj_step2 with sensors off: collisions, constraint solver, integration"},
      {"profile.sensors_s", "s", "rangefinders and pose sensors (mj_sensorPos with the LiDAR rays cast by sim/lidar_caster.h, mj_sensorVel) at the control rate"},
      {"profile.measure_s", "s", "sensor readout into the cars' measurements, LiDAR noise"},
      {"profile.perception_s", "s", "localisation, LiDAR perception, stuck escape, keep-right, the planner's view"},
      {"profile.planner_s", "s", "the planner or policy"},
      {"profile.control_s", "s", "goal approach, Ackermann controller, safety filter"},
      {"profile.pedestrians_s", "s", "pedestrian drivers"},
      {"profile.bookkeeping_s", "s", "health checks, trajectory rows, arrivals, contacts, collision events"},
      {"profile.video_s", "s", "rendering and encoding (0 without --video / --frames)"},
      {"profile.unaccounted_s", "s", "wall_s minus the parts (timers, loop overhead)"},
      {"agents[].name", "", "car prefix"},
      {"agents[].reached", "", "whether it arrived"},
      {"agents[].arrival_time", "s", "when (null: it did not)"},
      {"agents[].path_length", "m", "distance driven"},
      {"agents[].average_speed", "m/s", "path length / time driven"},
      {"agents[].collisions", "", "its collision events"},
      {"agents[].safety_steps.adjusted", "", "control steps in which the safety filter changed the command"},
      {"agents[].safety_steps.braking", "", "... braked"},
      {"agents[].safety_steps.recovering", "", "... backed off"},
  };
  f.insert(f.end(), rest.begin(), rest.end());
  return f;
}

std::vector<OutputSchema> MakeSchemas() {
  return {
      {"swarmnav.eval", 1, "json", "`swarmnav eval --json FILE`", EvalFields()},
      {"swarmnav.table2", 1, "json", "`table2.json` of `swarmnav table2` (one swarmnav.eval result per row and method)", TableFields()},
      {"swarmnav.table2.csv", 1, "csv", "`table2.csv` of `swarmnav table2`", Table2CsvFields()},
      {"swarmnav.generalisation", 1, "json",
       "`generalisation.json` of `swarmnav generalisation` (one swarmnav.eval result per row and method, with "
       "`results[].row`, the row's name)", GeneralisationFields()},
      {"swarmnav.generalisation.csv", 1, "csv", "`generalisation.csv` of `swarmnav generalisation`", GeneralisationCsvFields()},
      {"swarmnav.table3", 1, "json", "`<name>.json` of `swarmnav table3` (one swarmnav.eval result per cell)", TableFields()},
      {"swarmnav.eval.trace.csv", 1, "csv", "`swarmnav eval --trace FILE` (one row per body and step of the traced trial)", EvalTraceCsvFields()},
      {"swarmnav.rollout_table.csv", 2, "csv", "`<name>.csv` of `swarmnav rollout-table` (one row per scene and seed)", RolloutTableCsvFields()},
      {"swarmnav.rollout.metrics", 1, "json", "`metrics.json` of `swarmnav rollout` (and of each rollout-table run)", RolloutMetricsFields()},
      {"swarmnav.gap", 1, "json", "`gap.json` of `swarmnav gap` (the same episodes in the 2-D world and in MuJoCo)", GapFields()},
      {"swarmnav.rollout.trajectories.csv", 1, "csv", "`trajectories.csv` of `swarmnav rollout` (one row per body and control step)", TrajectoriesCsvFields()},
      {"swarmnav.train.csv", 1, "csv", "`train.csv` of `swarmnav train` (one row per epoch)", TrainFields()},
      {"swarmnav.rollout.events.csv", 1, "csv", "`events.csv` of `swarmnav rollout`", EventsCsvFields()},
  };
}

std::string CsvFieldLine(const std::string& text, size_t line) {
  std::istringstream in(text);
  std::string l;
  for (size_t i = 0; i <= line; ++i)
    if (!std::getline(in, l)) return "";
  return l;
}

// Leaf paths of a JSON value ("a.b", "a[].c"); `empty_arrays` gets the paths of empty arrays.
void Leaves(const nlohmann::json& j, const std::string& path, std::set<std::string>& out,
            std::set<std::string>& empty_arrays) {
  if (j.is_object() && !j.empty()) {
    for (auto it = j.begin(); it != j.end(); ++it) Leaves(*it, path.empty() ? it.key() : path + "." + it.key(), out, empty_arrays);
  } else if (j.is_array() && !j.empty() && (j.front().is_object() || j.front().is_array())) {
    for (const auto& e : j) Leaves(e, path + "[]", out, empty_arrays);
  } else if (j.is_array() && j.empty()) {
    empty_arrays.insert(path + "[]");
  } else {
    out.insert(path);
  }
}

}  // namespace

const std::vector<OutputSchema>& OutputSchemas() {
  static const std::vector<OutputSchema> schemas = MakeSchemas();
  return schemas;
}

const OutputSchema& FindOutputSchema(const std::string& id) {
  for (const OutputSchema& s : OutputSchemas())
    if (s.id == id) return s;
  throw std::logic_error("output schema '" + id + "' is not declared in eval/output_schema.cc");
}

std::string ResultsJson(const std::string& id, const std::vector<std::string>& results) {
  std::string out = "{\n\"schema\": \"" + id + "\",\n\"schema_version\": " +
                    std::to_string(FindOutputSchema(id).version) + ",\n\"results\": [\n";
  for (size_t i = 0; i < results.size(); ++i) out += (i ? ",\n" : "") + results[i];
  return out + "\n]\n}\n";
}

std::string CsvSchemaLine(const std::string& id) {
  return "# schema " + id + " " + std::to_string(FindOutputSchema(id).version) + "\n";
}

std::string CsvHeader(const std::string& id) {
  std::string line;
  for (const OutputField& f : FindOutputSchema(id).fields) line += (line.empty() ? "" : ",") + f.path;
  return line + "\n";
}

std::string OutputSchemasMarkdown() {
  std::ostringstream os;
  for (const OutputSchema& s : OutputSchemas()) {
    os << "### `" << s.id << "` (version " << s.version << ", " << s.format << ")\n\n" << s.files << ". "
       << (s.format == "csv" ? "First line `# schema " + s.id + " " + std::to_string(s.version) + "`, then the header:"
                             : "Members (`a.b`: b inside object a; `a[].b`: b of each element of array a):")
       << "\n\n| Field | Unit | Meaning |\n|---|---|---|\n";
    for (const OutputField& f : s.fields) os << "| `" << f.path << "` | " << f.unit << " | " << f.doc << " |\n";
    os << "\n";
  }
  return os.str();
}

std::vector<std::string> CheckOutputFile(const std::string& text, const std::string& source) {
  std::vector<std::string> problems;
  const size_t start = text.find_first_not_of(" \t\r\n");
  if (start != std::string::npos && (text[start] == '{' || text[start] == '[')) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(source + ": not valid JSON (" + e.what() + ")");
    }
    if (!j.is_object() || !j.contains("schema") || !j["schema"].is_string())
      throw InputError(source + ": no \"schema\" member (not a SwarmNav output file, or one written before schemas)");
    const std::string id = j["schema"].get<std::string>();
    const OutputSchema* s = nullptr;
    for (const OutputSchema& o : OutputSchemas())
      if (o.id == id && o.format == "json") s = &o;
    if (!s) throw InputError(source + ": unknown schema '" + id + "'");
    if (!j.contains("schema_version") || j["schema_version"] != s->version)
      problems.push_back("schema_version is not " + std::to_string(s->version));
    std::set<std::string> have, empty_arrays;
    Leaves(j, "", have, empty_arrays);
    std::set<std::string> declared;
    for (const OutputField& f : s->fields) {
      declared.insert(f.path);
      const bool unchecked = std::any_of(empty_arrays.begin(), empty_arrays.end(), [&](const std::string& a) {
        return f.path.rfind(a, 0) == 0;
      });
      if (!have.count(f.path) && !unchecked && !f.optional) problems.push_back("missing " + f.path);
    }
    for (const std::string& p : have)
      if (!declared.count(p)) problems.push_back("undeclared " + p);
    return problems;
  }
  const std::string first = CsvFieldLine(text, 0);
  const std::string prefix = "# schema ";
  if (first.rfind(prefix, 0) != 0) throw InputError(source + ": no \"# schema <id> <version>\" first line");
  std::istringstream ids(first.substr(prefix.size()));
  std::string id;
  int version = 0;
  ids >> id >> version;
  const OutputSchema* s = nullptr;
  for (const OutputSchema& o : OutputSchemas())
    if (o.id == id && o.format == "csv") s = &o;
  if (!s) throw InputError(source + ": unknown schema '" + id + "'");
  if (version != s->version) problems.push_back("schema version is not " + std::to_string(s->version));
  std::string header;
  for (const OutputField& f : s->fields) header += (header.empty() ? "" : ",") + f.path;
  const std::string have = CsvFieldLine(text, 1);
  if (have != header) problems.push_back("header is '" + have + "', declared '" + header + "'");
  return problems;
}

}  // namespace swarmnav
