// `meander ideal PLAN --out DIR`: the yardstick for a cleaning run (eval/ideal_coverage): the
// floor cleaned by a planner that knows the whole plan and drives without error, boustrophedon
// cells one after the other, with the same body, port and accounting as `meander clean`. What it
// repeats is what the floor itself makes repeated with this body and port; the rest of a real
// run's repeated coverage is the robot's planner's and its localisation's.

#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "common_flags.hpp"
#include "dock_argument.hpp"
#include "fixed_format.hpp"
#include "meander/core/angles.hpp"
#include "meander/core/progress.hpp"
#include "meander/eval/coverage_drawing.hpp"
#include "meander/eval/ideal_coverage.hpp"
#include "meander/eval/repeat_causes.hpp"
#include "meander/io/atomic_file.hpp"
#include "plan_argument.hpp"

namespace meander::app {
namespace {

struct IdealFlags {
  std::string dock;
  double px_per_metre = 0.0;
};

}  // namespace

void RegisterIdealCommand(CLI::App& app) {
  auto flags = std::make_shared<CommonFlags>();
  auto plan_arg = std::make_shared<PlanArgument>();
  auto ideal = std::make_shared<IdealFlags>();
  CLI::App* cmd = app.add_subcommand(
      "ideal",
      "The yardstick: the plan cleaned by boustrophedon cells planned on the TRUE floor and driven without error "
      "(same body, port and accounting as `clean`)");
  cmd->footer(
      "Writes coverage.png, repeats.png, coverage.pgm/.yaml, metrics.json and summary.txt. Options: section "
      "ideal (see `meander config --dump`), e.g. --set ideal.direction_deg=90 --set ideal.transit_repeat_weight=0.");
  AddPlanArgument(cmd, *plan_arg);
  AddOutFlag(cmd, *flags, true, "Output folder");
  AddConfigFlags(cmd, *flags);
  cmd->add_option("--dock", ideal->dock, "Start pose x,y,theta (default: the plan's dock, else one chosen)");
  cmd->add_option("--px-per-metre", ideal->px_per_metre, "Scale of the pictures (0 = default; max 400)")
      ->check(CLI::Range(0.0, 400.0));
  cmd->callback([flags, plan_arg, ideal]() {
    const AppConfig config = LoadAppConfig(*flags);
    const world::FloorPlan plan = LoadPlanArgument(*plan_arg);
    eval::CoverageOptions coverage;
    coverage.port_width = config.cleaner.port_width;
    coverage.robot_radius = config.robot.radius();
    coverage.robot_height = config.robot.height;
    const DockChoice dock = ResolveDock(ideal->dock, plan, coverage);
    io::EnsureDirectory(flags->out);

    const auto t0 = std::chrono::steady_clock::now();
    ProgressBar bar("ideal", 100.0);
    const eval::IdealCoverageRun r = eval::RunIdealCoverage(plan, dock.pose, coverage, config.ideal,
                                                            [&bar](double share) { bar.Update(100.0 * share, "cells"); });
    bar.Finish();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    const std::string dir = flags->out + "/";
    eval::CoverageDrawOptions draw;
    draw.robot_radius = config.robot.radius();
    draw.robot_height = config.robot.height;
    draw.px_per_metre = ideal->px_per_metre;
    draw.title = plan.name + " ideal: coverage " + Fixed(100 * r.report.coverage, 1) + " %, repeated " +
                 Fixed(100 * r.report.repeated, 1) + " %, " + std::to_string(r.cells) + " cells, path " +
                 Fixed(r.path_length_m, 0) + " m";
    eval::DrawCoverage(plan, r.floor, *r.cleaned, r.path, draw).SavePng(dir + "coverage.png");
    draw.title = plan.name + " ideal: repeated " + Fixed(100 * r.report.repeated, 1) + " % of " +
                 Fixed(r.report.cleaned_m2, 1) + " m^2 cleaned, by cause";
    eval::DrawRepeatCauses(plan, r.floor, r.repeat_causes, *r.cleaned, r.report.cleaned_m2, draw)
        .SavePng(dir + "repeats.png");
    eval::WriteCoverageCountMap(*r.cleaned, dir + "coverage.yaml");

    nlohmann::ordered_json m = {
        {"plan", plan.source},
        {"dock", {dock.pose.x, dock.pose.y, dock.pose.theta}},
        {"dock_source", dock.source},
        {"coverage", r.report.coverage},
        {"repeated", r.report.repeated},
        {"cleanable_m2", r.report.cleanable_m2},
        {"cleaned_m2", r.report.cleaned_m2},
        {"missed_m2", r.report.missed_m2},
        {"missed_edge_m2", r.report.missed_edge_m2},
        {"path_length_m", r.path_length_m},
        {"transit_length_m", r.transit_length_m},
        {"lane_length_m", r.lane_length_m},
        {"turn_angle_rad", r.turn_angle_rad},
        {"time_s", r.time_s},
        {"direction_deg", RadToDeg(r.direction)},
        {"cells", r.cells},
        {"lanes", r.lanes},
        {"cells_unreached", r.cells_unreached},
        {"tour_length_m", r.tour_length_m},
        {"greedy_tour_length_m", r.greedy_tour_length_m},
        {"wall_time_s", wall_s},
    };
    nlohmann::ordered_json by_cause = nlohmann::ordered_json::object();
    for (size_t k = 1; k < eval::kRepeatCauses; ++k)
      by_cause[eval::ToString(eval::RepeatCause(k))] = r.repeat_causes.m2[k];
    m["repeated_by_cause_m2"] = by_cause;
    io::WriteFileAtomic(dir + "metrics.json", m.dump(2) + "\n");

    std::ostringstream sum;
    sum << plan.name << ", the ideal run (the true floor planned, driven without error)\n"
        << "coverage " << Fixed(100 * r.report.coverage, 1) << " % of " << Fixed(r.report.cleanable_m2, 1)
        << " m^2 cleanable, repeated " << Fixed(100 * r.report.repeated, 1) << " % (transits "
        << Fixed(r.repeat_causes.m2[size_t(eval::RepeatCause::kTransit)], 2) << " m^2, cells over cells "
        << Fixed(r.repeat_causes.m2[size_t(eval::RepeatCause::kParts)], 2) << " m^2, within a cell "
        << Fixed(r.repeat_causes.m2[size_t(eval::RepeatCause::kWithinPart)], 2) << " m^2)\n"
        << r.cells << " cells, " << r.lanes << " lanes along " << Fixed(RadToDeg(r.direction), 2) << " deg; path "
        << Fixed(r.path_length_m, 1) << " m (lanes " << Fixed(r.lane_length_m, 1) << " m, transit "
        << Fixed(r.transit_length_m, 1) << " m), turns "
        << Fixed(RadToDeg(r.turn_angle_rad), 0) << " deg, about " << Fixed(r.time_s / 60.0, 1) << " min\n";
    if (r.cells_unreached > 0) sum << r.cells_unreached << " cells could not be reached\n";
    sum << "dock (" << Fixed(dock.pose.x, 3) << ", " << Fixed(dock.pose.y, 3) << ", " << Fixed(dock.pose.theta, 3)
        << ") from " << dock.source << "\n";
    io::WriteFileAtomic(dir + "summary.txt", sum.str());
    std::printf("%s", sum.str().c_str());
  });
}

}  // namespace meander::app
