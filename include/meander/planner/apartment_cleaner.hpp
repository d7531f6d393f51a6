#pragma once
// The upper layer (paper §10.1, DESIGN.md §2): cleans a whole apartment with adjoining meander
// parts. Robot side — it sees the body only through control::RobotInterface and knows only what
// it built itself:
//   1. the first part starts at the dock along the wall (§4.1, range correction on lane 0);
//   2. while it cleans, the range readings of every map node go into the occupancy octree at the
//      node's ESTIMATED pose, the body's estimated footprint is marked free, and the suction port
//      at the estimated poses is the belief of what was cleaned;
//   3. when a part ends, the PartCandidateGenerator proposes first lanes along the parts'
//      borders, the objective ranks them against the transit cost, OMPL plans the transit to the
//      best (a failed plan drops the candidate), the PathFollower drives it while the particle
//      filter corrects by homing against map nodes around the robot (§10.1: "continuously
//      updating the position estimate by referring to nearby landmark views");
//   4. the next part starts there, its first lane guided by the border lane's nodes;
//   5. when no candidate is worth a part, the robot returns to the dock (§10.1).

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "meander/control/lane_controller.hpp"
#include "meander/control/robot_interface.hpp"
#include "meander/core/robot_geometry.hpp"
#include "meander/homing/homing_method.hpp"
#include "meander/localization/particle_filter.hpp"
#include "meander/meander/meander_part.hpp"
#include "meander/meander/meander_part_options.hpp"
#include "meander/occupancy/occupancy_map.hpp"
#include "meander/occupancy/port_coverage.hpp"
#include "meander/planner/coverage_planner.hpp"
#include "meander/planner/gain_trust.hpp"
#include "meander/planner/leftover_sweep.hpp"
#include "meander/planner/mission.hpp"
#include "meander/planner/part_candidate_generator.hpp"
#include "meander/planner/part_objective.hpp"
#include "meander/planner/part_ranking.hpp"
#include "meander/planner/path_follower.hpp"
#include "meander/planner/relocalization.hpp"
#include "meander/planner/retrace.hpp"
#include "meander/planner/room_segmentation.hpp"
#include "meander/planner/start_stretch_matcher.hpp"
#include "meander/planner/transit_cost_map.hpp"
#include "meander/planner/transit_planner.hpp"
#include "meander/planner/wall_follower.hpp"
#include "meander/topomap/landmark_selector.hpp"
#include "meander/topomap/topo_metric_map.hpp"

namespace meander::planner {

struct ApartmentCleanerOptions {
  int max_parts = 300;                // safety limit on meander parts
  double max_sim_time = 6 * 3600.0;   // [s] safety limit of simulated time
  int lane_snapshots = 200;           // max snapshots per lane in a clean run (the §8.2 experiment: 20)
  // [m] a lane ends when the obstacle ahead is this close to the front (the part option's §8.3
  // value of 0.3 leaves a strip of about 0.3 m uncleaned before every wall a lane runs toward).
  double front_stop = 0.05;
  // [m] lanes along walls hold the body this far from the wall (side beams), closer last lanes keep
  // this from the obstacle beside them: the port reaches the floor along walls only this close.
  double wall_clearance = 0.03;
  int part_lanes = 100;               // max lanes per part in a clean run (the §8.2 experiment: 14)
  // [m] lane distance of a clean run's parts, and the offset of a part's first lane from the
  // border nodes it starts beside (the part's and the candidates' lane_distance). The paper's
  // 0.3 m equals the port's width, so every centimetre a true lane strays from its neighbour
  // leaves a line of floor between them unswept, and the belief's cleaned map, drawn at the
  // estimates, keeps such lines where estimates of neighbouring lanes are a few centimetres
  // apart; later parts chase both (session 22, session 30).
  double lane_distance = 0.3;
  // [rad] a first lane along a wall ends where its range corrections turn the estimate by more
  // than this within part.wall_bend_window (MeanderPartOptions::wall_bend_limit, off in the
  // paper's part): apartments have docks and wall candidates beside islands, pillars and round
  // furniture, whose walls a straight-wall correction would follow round.
  double wall_bend_limit = 0.3;
  // [m] the first lane from the dock ends after this much travel without the side beams seeing
  // the wall it follows (PartSpec::wall_lost_distance). Not for the first lanes of parts along
  // the belief's walls: their length is the wall's in the belief already, and their "wall" is
  // often furniture the beams see only at its legs (10 min-warping family runs, session 22: with
  // them too, 90.3 -> 89.6 %).
  double wall_lost_distance = 1.0;
  double port_width = 0.3;            // [m] suction port for the belief of what was cleaned (DESIGN.md §5)
  double belief_extent = 25.0;        // [m] the belief maps cover +-this around the dock
  double belief_resolution = 0.05;    // [m] 2-D planning grid
  double fine_cleaned_resolution = 0.025;  // [m] the cleaned map the sweeps look at (the last cm along walls)
  double scan_spacing = 0.05;         // [m] travel between occupancy updates on transit / footprint marks
  bool corrections = true;            // homing corrections on transit paths
  double transit_correction_distance = 0.1;  // [m] a homing correction every D on transit (§3.3: D = 0.1)
  double transit_landmark_radius = 1.0;       // [m] landmarks for transit corrections within this
  int transit_landmark_sectors = 4;           // at most one per sector: constraints in different directions (§10.4)
  // [m] every map node of a part also homes against other parts' nodes within this (0: off). 1 m,
  // min-warping, 10 seeds (session 10, edge_homing off): apartment_a 87.2 -> 90.7 %, docked 7 -> 9;
  // but the family apartment ended off the dock more often (session 11: 4 of 10 docked against 6),
  // every time after an edge pass that lost the estimate. With the relocalization (session 12,
  // docs/RESULTS.md), 10 seeds: family 85.9 -> 86.3 %, docked 8 -> 10; apartment_a 89.4 -> 90.7 %,
  // 8 -> 10; studio 91.7 -> 91.5 %, 10 both. On, 1 m.
  double part_cross_landmark_radius = 1.0;
  // Landmarks on transits, on first lanes without a border lane and across parts are only map
  // nodes the robot's occupancy map shows in sight: no occupied cell on the line between the
  // estimate and the node's estimate (occupancy/sight_line.hpp). By distance alone, a robot in the
  // hall took the living room's nodes behind the wall, 0.5 m away; min-warping matched none of
  // them, and the first lane drove 2 m on odometry and turned the hall by 0.3 rad in the belief
  // (family apartment, min-warping, seeds 1, 3, 4, 7: the first lane into the hall, session 20).
  // Off: measured with min-warping (docs/RESULTS.md, session 20), the family apartment lost its
  // heading less often (4.6 against 9.7 % of the time over seeds 1-10, 5.9 against 7.1 % over
  // seeds 11-20) and its seed 3 gained 2.5 points, but coverage was lower (seeds 11-20: family
  // 89.7 against 90.6 %, apartment_a 92.7 against 94.0 %). Family seed 15 lost 4.8 points with
  // its heading lost 31 % of the time: belief cells seen at a drifted estimate block the sight
  // lines and leave the robot with no landmark at all.
  bool landmark_sight_lines = false;
  // [m] with landmark_sight_lines, landmarks are searched this far (instead of
  // transit_landmark_radius and part_cross_landmark_radius): the nodes in sight along a corridor
  // lie further back than the ones behind its walls.
  double sight_landmark_radius = 1.0;
  int max_drops = 3;                  // a start that failed this often (from different places) is dropped for good
  double retry_distance = 0.5;        // [m] a failed start is retried only from at least this far away
  int max_stuck_backups = 6;          // backups along the trail (1, 2, 4, ... m) when nothing is reachable, per part
  int max_plan_attempts = 1000;       // OMPL queries per decision and margin, best-ranked candidates first
  int max_replans = 2;                // a bumped transit is re-planned this often, then dropped
  double min_part_gain = 0.05;        // [m^2] a part that cleaned less drops its start (no retry loops)
  double drop_radius = 0.15;          // [m] candidates starting this close to a dropped one are skipped
  // [m] a transit that ended at the bumper is a strike against every start this close to where it
  // bumped (0: only against its own start)
  double bump_strike_radius = 0.6;
  double backoff = 0.05;              // [m] reverse this far after a bump before planning a transit
  int extra_lanes = 100;              // a planned part may run this many lanes beyond its prediction (it stops at cleaned floor)
  // When no border candidate is worth a part, look for first lanes anywhere on known-free,
  // uncleaned floor (PartCandidateGenerator::GenerateFreeFloor) before going home.
  bool free_floor_fallback = true;
  // Free-floor candidates compete with the border candidates at every decision (not only when
  // no border candidate is worth a part).
  bool free_floor_always = false;
  // Finish the room first: while a candidate worth a part starts in the room the robot stands in
  // (SegmentRooms on the belief, options `rooms`), the best of those is taken before any
  // elsewhere (issue 5: "covered room by room"). Off: the objective alone chooses.
  bool room_first = false;
  // A first lane along a wall (BorderKind::kAlongWall) is corrected by the range sensors against
  // that wall (§3.4), like part 0's; off: by homing against nearby nodes.
  bool wall_lanes = true;
  // [m] transit margin used when nothing can be reached with transit.margin (a lane may end in a
  // corner of known-free floor too tight for the full margin).
  double tight_margin = -0.04;
  // A bump marks the contact on the body's rim as occupied in the occupancy map (table legs the
  // 8 beams miss would otherwise be planned through again and again). Off by default: measured on
  // the shipped plans (docs/RESULTS.md) it cuts collisions 5-10x but also coverage, because marks
  // at drifted estimates close passages in the belief.
  bool mark_contacts = false;
  // Bumper contacts are obstacles for the candidate generator (not for transit paths).
  bool contacts_in_candidates = true;
  // When no transit home can be planned, drive home along the estimated path backwards.
  bool trail_home = true;
  // On transits, sweeps and the edge pass, the particle filter also corrects with the range
  // readings against the robot's own occupancy map (localization/map_range_correction.hpp; not
  // in the paper), every map_correction_spacing of travel, on a field rebuilt every
  // map_field_refresh of travel and after every part. Only with `corrections`. Measured with
  // min-warping over 10 seeds (docs/RESULTS.md, sessions 8-9; ray cast beam model, the filter's
  // default): studio 91.2 %, apartment_a 85.5 %, family 82.3 % against 82.0 / 78.4 % without.
  // The likelihood-field model gave about the same with min-warping but cost apartment_a 15 points
  // with the noise model; the ray cast does not.
  bool map_correction = true;
  bool map_correction_parts = false;  // the same at the parts' map nodes (PartSpec::before_node; measured no better)
  double map_correction_spacing = 0.2;  // [m]
  double map_field_refresh = 2.0;       // [m]
  // Back at the dock by its estimate, the robot homes on the view it stored there (map node 0):
  // steps of dock_homing_step along the home vector, at most dock_homing_steps, when the
  // estimate is within dock_homing_radius of the dock.
  // Planned paths or trails home, each after a bump (8 left 3 of 15 noisy runs short of the dock
  // after the edge pass had brought them among table legs: measured, docs/RESULTS.md session 5).
  int return_attempts = 20;
  // The way home gives up after this many attempts in a row that end within 0.1 m of where they
  // began (a caged body: each attempt is an escape of escape_tries headings).
  int return_stuck_attempts = 5;
  // When no way home can be planned, first the way the body came, 0.5, 1, 2, ... m, this many
  // times (each a planning attempt again), then the trail home (measured: family apartment,
  // perfect localisation, seed 5: in a pocket behind a chair and under a desk, three retraces of
  // 3.5 m in all and 20 trails home, each cutting a corner through the legs, got it nowhere).
  int return_retraces = 7;
  // When the way home's own bumper contacts leave no planned way, it is planned on the belief
  // alone, up to this many times, before the retraces and the trail (0: never). Measured
  // (docs/RESULTS.md, session 29) with 1: home in apartment_a, perfect localisation, seed 3 with
  // configs/low_repeat.yaml (4.9 m out without it), min-warping seeds 1-10 unchanged within
  // 0.2 points, but with the noise model apartment_a 45 more collisions a run and seed 6 not
  // home: contacts at a drifted estimate are often real obstacles the belief lacks. So 0.
  int return_plain_plans = 0;
  // [m] a way home that bumps before this is wedged: Escape(). Under a chair the body drives up
  // to 0.1-0.2 m before a leg stops it.
  double escape_distance = 0.3;
  // [m] a way home that bumps this near where an earlier attempt of the same drive bumped is
  // wedged too, however far it drove: half out of a cage, it hit the same leg again (0: only
  // escape_distance says so).
  double escape_repeat_radius = 0.15;
  // Escape() (planner/wedge_escape.hpp) turns to escape_tries headings in turn (golden-angle
  // steps, so that no two repeat) and drives each until it bumps or has run escape_run, then back.
  // Only a run that long says the body is out: under a chair (legs 0.34 m apart, 5 mm to spare
  // each side) the body moves a few cm in any direction without a bump and is out only 0.39 m
  // from the chair's centre. Before (eight headings, out after 0.05 m), bodies under chairs
  // "escaped" inside the cage and never got home (apartment_a seed 7, family seed 6, min-warping,
  // session 20). From the cage's far side the way out is 0.39 + 0.13 m: 0.4 m there reported
  // the body out while it stood in a gap (family apartment, perfect localisation, seed 1, session
  // 29), so 0.6. Every escape_recentre tries (from the first) it probes the free space around it
  // and moves to its middle (WedgeEscapeOptions::recentre_every).
  double escape_run = 0.6;            // [m]
  int escape_tries = 150;
  int escape_recentre = 6;
  double return_time = 1800.0;        // [s] the way home may run this long beyond max_sim_time
  bool dock_homing = true;
  double dock_homing_step = 0.1;    // [m]
  int dock_homing_steps = 40;
  double dock_homing_radius = 1.0;  // [m]
  // When nothing is worth a part, drive to the nearest reachable edge of the known-free floor
  // (unknown floor within exploration_reach) and decide again; at most this often per run.
  int max_explorations = 30;
  // When nothing is left to try (candidates dropped, explorations and backups used), forget the
  // failures and try again from where the backups left the body, at most this often per run.
  int fresh_starts = 1;
  double exploration_reach = 0.5;  // [m]
  // ... and, when above 0, only where the body could pass into the unknown floor
  // (ExplorationGoalOptions::min_opening). Off: the drives to gaps in seen walls clean floor near
  // walls and furniture on the way (min-warping, 20 seeds, 0.33: apartment_a 94.0 -> 93.5 %,
  // no time saved; with perfect localisation 5-10 % less time, docs/RESULTS.md session 21).
  double exploration_opening = 0.0;  // [m]
  // ... and, when above 0, only where that unknown floor is somewhere this wide
  // (ExplorationGoalOptions::min_unknown_width): not the unknown lines in front of walls the
  // beams met at a grazing angle. 0: off. Measured with exploration_opening 0.33 and 0.25
  // (session 28, docs/RESULTS.md): perfect localisation, seeds 1-3, 12-15 % shorter paths, repeated
  // coverage 0.7-2.6 points lower, coverage within 0.6 points; min-warping, seeds 1-5, family
  // apartment 90.3 -> 88.0 % (3 of 5 home; seeds 6-10 90.6 against 90.4 %). Off.
  double exploration_min_unknown = 0.0;  // [m]
  // When no part is worth it, sweep up what the parts left (PlanLeftoverSweep: along walls and
  // furniture, corners, narrow passages) before going home; at most max_sweeps sweeps per run.
  bool sweeps = true;
  int max_sweeps = 400;
  // Sweeping ends after this many sweeps in a row that clean less than sweep.min_gain. 20 was
  // measured (session 17): perfect localisation +0.3 / +0.1 / +1.1 points (studio / apartment_a /
  // family, seeds 1-5) for 9-47 min more; min-warping, 10 seeds, +0.1 / 0 / +0.3 but one family
  // run undocked (seed 10: twenty failed transits to sweeps, then lost on the way home).
  int max_fruitless_sweeps = 6;
  // After each part, up to local_sweeps sweeps of the floor it left right beside it (starting
  // within local_sweep_approach, worth local_sweep_gain), while the estimate is fresh. 0: off.
  int local_sweeps = 0;
  double local_sweep_approach = 0.5;  // [m]
  double local_sweep_gain = 0.2;      // [m^2]
  double sweep_lookahead = 0.1;  // [m] pure-pursuit look-ahead on sweep paths (they hug walls)
  double sweep_bump_radius = 0.4;  // [m] a sweep stopped by the bumper leaves its targets this near
  // The final sweeps leave the floor within 0.1 m of walls (edge band) that lies within
  // edge_trail_reach of the edge pass's estimated trail: the pass's port swept it, even where
  // the belief shows a sliver left between the wall and a trail drawn at a drifted estimate
  // (family apartment, min-warping, seed 1: the six sweeps ran along the walls by the dock,
  // bumped at once and cleaned 0.02 m^2). 0: off. Min-warping, 10 seeds: family 88.7 -> 89.0 %
  // (no seed lower), studio and apartment_a unchanged, all docked.
  double edge_trail_reach = 0.35;  // [m]
  double edge_trail_band = 0.1;   // [m] the wall band: cells this near a cell seen occupied
  // On sweeps, a wall the side beams (±90°, ±60°) see parallel within reach pulls the body to
  // edge_clearance from it, by at most edge_reach off the planned path: the belief's 5 cm cells
  // keep planned paths a few centimetres off walls, the strip along them needs the sensors.
  bool hug_edges = true;
  double edge_clearance = 0.01;  // [m]
  double edge_reach = 0.12;      // [m]
  int hug_recoveries = 0;        // bumps against a hugged wall a sweep goes on from (further off); 0: a bump ends the sweep
  // The filter learns the wheels' differential scale error from its corrections
  // (localization::WheelCalibration): without it the paper's η = ∓0.025 turns the estimate by
  // 0.16 rad per metre wherever corrections are sparse (transits, sweeps, retraces). It learns
  // 0.016-0.035 for the true 0.025 (docs/RESULTS.md, session 4).
  bool calibrate_wheels = true;
  // After the parts, an edge pass: from the dock (the one place the robot knows is beside a wall)
  // the WallFollower drives along the walls, through the doors and round the furniture standing
  // against them, until its estimate is back at the dock. The parts' lanes end 5 cm before walls
  // and the suction port runs through the body's centre, so they leave a 0.2 m band before every
  // wall they run toward; the pass cleans it in one go, a centimetre or two from the wall.
  bool edge_pass = true;
  double edge_pass_length = 400.0;   // [m] the pass ends after this much at the latest
  int edge_pass_bumps = 80;          // ... or after this many bumps (light touches at 5 mm: 40 ended 2 of 15 noisy passes early)
  double edge_loop_radius = 0.3;     // [m] the loop is closed when the estimate is back this near the start
  double edge_loop_departure = 1.0;  // [m] ... after having been this far from it
  double edge_loop_overlap = 0.6;    // [m] and goes on this far past it
  int edge_stuck_bumps = 6;          // this many bumps within edge_stuck_distance of travel: wedged
  double edge_stuck_distance = 0.3;  // [m]
  // Caged: the last edge_cage_bumps bumps all within edge_cage_radius of their mean place, however
  // far the pass drove between them (under a chair, bouncing off its legs: family apartment,
  // perfect localisation, seed 1, session 29, 75 bumps in 240 s, never 6 within 0.3 m of travel).
  // The body escapes (Escape(), as on the way home) and goes round as after a wedge. The escape
  // turns and drives with no correction, and an estimate on the filter may not survive it: with
  // 12 bumps within 0.25 m, family apartment, noise model, seed 4, the pass ended "lost" after
  // 53 m (coverage 93.4 -> 85.5 %), with 20 within 0.2 m it never escaped and went on as before;
  // the caged pass above escaped with both. 0: off.
  int edge_cage_bumps = 20;
  double edge_cage_radius = 0.2;     // [m]
  // Wedged (between a wall and a chair leg, in a gap a hair narrower than the body), the body
  // backs out edge_wedge_retreat along its trail and goes on round what wedged it, the wall
  // followed edge_bypass_offset further off for edge_bypass_length; the pass ends only at the
  // edge_wedges-th wedge. Before (session 12), the first wedge ended the pass, and with it the
  // band along every wall after it (min-warping, 10 seeds: 4 of 10 apartment_a passes, at 5-72 m
  // of about 90, those runs 80.5-90.4 % against 92.5-94.2 % for the closed loops).
  int edge_wedges = 4;
  double edge_wedge_retreat = 0.4;   // [m]
  double edge_bypass_offset = 0.15;  // [m]
  double edge_bypass_length = 1.0;   // [m]
  // A pass that ended wedged (or at edge_pass_bumps) left the walls beyond the wedge: a second
  // pass from the dock the other way round (the wall on the other side) reaches them from their
  // other end, and ends where it meets the first pass's trail (edge_loop_radius of it). Measured:
  // family apartment, min-warping, seeds 9 and 10, the first pass wedged among chair legs after
  // 47 and 22 m of about 95, and the living room's and the master bedroom's walls were never
  // followed (83.4 and 84.1 % against 88-90 % for the other seeds).
  bool edge_reverse = true;
  // After the edge pass (and the pass the other way round), parts again on what the belief knows
  // then: the pass scans the floor along every wall it follows, corners and rooms the parts never
  // reached among them. Measured (session 19, min-warping, 10 seeds): family apartment 89.0 ->
  // 89.2 % (every seed +0.0 ... +0.6), studio 92.0 -> 91.9 %, apartment_a 93.3 -> 93.5 %, 30/30
  // docked; 2-3 parts and about 20 min more a run.
  bool parts_after_edge_pass = true;
  // The edge pass right after part 0, before all other parts (off: after them). The pass then
  // cleans the band along every wall once, before any part chases it with a two-lane part along
  // the wall and a transit to it, and the parts that follow see that band cleaned in the belief.
  // But the pass runs on part 0's map only: it corrects with its range beams against the map it
  // is drawing itself (no homing, edge_homing off), and what it drew at a drifted estimate is the
  // map the parts after it are planned on. parts_after_edge_pass is then moot. Measured (session
  // 25, seeds 1-5, docs/RESULTS.md): perfect localisation, repeated coverage 86.0 / 82.6 / 84.5 ->
  // 70.3 / 66.2 / 70.4 % (studio / apartment_a / family), half the parts, 18-30 % less time,
  // coverage 0.2-1.7 points lower; min-warping, 3 of 15 runs docked, the pass lost in its own map
  // (it needs loop closure). Off.
  bool edge_pass_first = false;
  // With edge_pass_first: right after the pass, the floor still to clean inside the walls the
  // pass drew (known free or unseen, not seen occupied) is planned as rooms, cells (lanes along
  // each room's own walls) and one tour (planner/coverage_planner), each cell one part driving its
  // planned lanes, the rest planned again after a discrepancy; the usual candidates then take what
  // is left (parts_after_cells). The layout of `meander ideal`, on the robot's own map. Off
  // (`meander clean --planner planned` sets it; docs/RESULTS.md "Planned coverage").
  bool cell_tour = false;
  double cell_edge_strip = 0.1;  // [m] with cell_tour: a strip this wide beside a cell's lanes gets a lane
  // With cell_tour: how often the rest of the tour may be planned again on the belief after the
  // plan and the floor disagreed (a transit that did not get there, a lane cut short, a lane
  // switch blocked).
  int cell_replans = 30;
  double cell_min_lane = 0.1;  // [m] with cell_tour: extra lanes shorter than this are left out
  // With cell_tour: a lane centre keeps robot radius + candidates.lane_margin + this many belief
  // cells from every occupied cell (the cell's own extent: an occupied cell may be hit anywhere in it).
  double cell_clearance_cells = 1.4142;
  // Lanes of part 0 from the dock (0: part_lanes). A plan of the whole floor (cell_tour) wants
  // the dock's room in its cells rather than in part 0's lanes, which end where their rules say.
  int first_part_lanes = 0;
  // After the cell tour, the usual candidates for what it left (false: the sweeps only).
  bool parts_after_cells = true;
  // On the edge pass (and the island passes), a straight wall beside the body, while the estimate
  // heads within edge_axes_tolerance of the dock wall's direction or a right angle to it, corrects
  // the estimate as a line in exactly that direction (planner/axis_wall_tracker.hpp, §3.4's wall
  // correction): the pass's heading held by the walls where there is no map to home against.
  // Assumes walls at right angles (off: no such assumption). Measured (session 25, min-warping,
  // seeds 1-5): with edge_pass_first, 11 of 15 passes still ended at the bump limit, the position
  // drifting 0.65 m where the heading held, and 2 of 15 runs docked; after the parts (measured
  // before the tracker's ±pi fix), coverage -0.5 ... +0.3 points, two passes ended at the bump
  // limit (none without). Those runs had a tracker that could not correct a heading already off
  // by more than 0.13 rad (fixed in session 26: the gate on the line as the estimate sees it);
  // with the fix, tolerance 0.6 and the loop closure below, the studio's passes came back 0.01-0.43
  // rad off after 32 m, against 0.5-1.6 rad without the fix. Off.
  bool edge_wall_axes = false;
  // Loop closure of the edge pass by its views (planner/start_stretch_matcher.hpp): the pass
  // keeps views of its first metre along the dock's wall; when it drives that stretch again,
  // the match tells where it truly is by the start's estimate, the correction is spread back along
  // the pass by wheel travel (planner/loop_correction.hpp), and what the pass drew in the robot's
  // maps (cleaned floor, range scans, traversed disks, bumper contacts) is drawn again at the
  // corrected poses. The loop then counts as closed at the match, not when the drifted estimate
  // happens to come near the start. Needs the camera's images: `meander clean` renders them for
  // it whatever the homing method; a robot without a camera changes nothing. Measured (session
  // 26, min-warping, seeds 1-5, with edge_pass_first and the settings of
  // configs/edge_pass_first.yaml): every pass of 15 knew its start at its first return, 31-103 m
  // on, 15 of 15 runs home (3 of 15 without), repeated coverage 73.6 / 68.4 / 75.2 % (studio /
  // apartment_a / family; defaults 84.3 / 82.8 / 85.1 %), coverage 90.9 / 90.8 / 88.4 % (defaults
  // 91.8 / 93.8 / 90.3 %). On the public plans (noise model, filter, seed 1) the pass first with
  // it repeats more than the defaults on seven of ten. Off.
  bool edge_loop_closure = false;
  // The wall loops (edge pass, island passes) store a map node every part.node_distance of their
  // trail (view, range readings, the filter's cloud), one lane per loop: the previous lane of the
  // planned cells beside the walls (§10.1), so that their first lanes home against something.
  bool edge_nodes = false;
  double edge_axes_tolerance = 0.2;  // [rad]
  // [m^2] with the edge pass and parts_after_edge_pass, the parts before the pass are only those
  // worth this much (0: objective.min_gain, one round as before); the small ones come after it,
  // when the pass has cleaned the band along the walls that most of them would chase (two-lane
  // parts along walls: 90 of the family apartment's 125 parts, session 7), so that fewer are
  // worth it. Measured (session 24, min-warping, seeds 1-5, docs/RESULTS.md): where the pass
  // closed its loop, repeated coverage 71-78 % against 81-86 % and the parts' own 29-42 % against
  // 52-55 %, coverage within a point; but the pass, run on a map of fewer parts, got lost or
  // ended at its bump limit in 4 of 15 runs (0.3 and 1.0 both), and 1 (0.3) and 5 (1.0) runs
  // ended off the dock (against 0 of 15). Off until the pass holds its estimate on a sparser map.
  double first_round_min_gain = 0.0;
  // After the edge pass, passes round the walls and furniture it never went round (WallIsland:
  // the wall between three doors that open into each other, a bed in the middle of a room), at
  // most this many, nearest first (0: off); islands with a rim shorter than island_min_rim [m]
  // (legs, posts) are left. Measured (session 19, min-warping, 10 seeds, with the wall
  // follower's corner-zone fix): family apartment 90.0 % (9/10 docked) without, 90.3 % (10/10)
  // with; the family's one island is the wall between the living room's, the kitchen's and the
  // hall's doors (11 m of rim). Studio and apartment_a have none (one apartment_a seed of ten).
  int island_passes = 8;
  double island_min_rim = 1.5;
  // [rad] the pass ends when the homing compass against the map nodes disagrees with the
  // estimate by this much on average (running mean over about 100 landmarks, each clipped at
  // 0.5 rad): the estimate is lost in the robot's own map, and a pass that cannot see its start
  // again only drives it further. Measured along walls, studio: a mean of about 0.1 (noise model)
  // and 0.15 (min-warping) while the estimate holds.
  // 0.4: with map_correction on, 0.3 ended passes as lost whose estimate was within 0.05 m of the
  // truth (session 8).
  double edge_lost_disagreement = 0.4;
  // Homing corrections on the edge pass. Off: the pass still homes (the lost test above needs the
  // compass disagreement) but corrects only with the range beams against the robot's map. A body
  // 1 cm from the wall sees the wall at a parallax no map node saw it at, and min-warping's wrong
  // compass there turned estimates round on the pass (family seeds 2 and 4, session 9: lost, 4.7
  // and 7.5 m off the dock; off: docked within 0.07 m). Off by default since session 12, with the
  // cross landmarks above (measured together, 10 seeds; the relocalization still uses the pass's
  // homing results).
  bool edge_homing = false;
  // Range scans of the edge pass written into the robot's occupancy map. Off: the pass corrects
  // against the map its parts and transits built and does not redraw the walls it follows at its
  // own, possibly drifting, estimate, which the map correction would then follow (apartment_a,
  // min-warping, seed 5: 7.1 m off the dock with, 0.08 m without; but over 10 seeds, with the cross
  // landmarks, 89.3 % and 7 docked against 90.7 % and 9 with). On by default.
  bool edge_map_updates = true;
  // The correction against the robot's own map (map_correction) on the edge pass as well. Off:
  // the pass predicts from odometry (and the axis walls, edge_wall_axes) alone, and does not
  // follow the walls it drew itself at a drifting estimate.
  bool edge_map_correction = true;
  // [per m of wheel travel] k_odo of the prediction on the edge and island passes (< 0: the
  // filter's, §3.2). The paper's k_odo spreads the cloud for corrections every 0.1 m; on a pass
  // with none for metres its heading spread reaches 0.8 rad after 5 m, and the cloud's MEAN then
  // travels about a fifth less than the body (the mean of headings spread that wide is a shorter
  // vector). 0: the cloud moves as one pose, dead reckoning with the learned wheel scale.
  double edge_k_odo = -1.0;
  // [m] with the edge pass on, floor this near an obstacle of the belief map is no part's gain
  // (EdgePassBand): the pass's port reaches 0.02-0.32 m from the wall it follows, so a part
  // chasing that band (two-lane parts along walls, each a transit) cleans it twice. 0: parts
  // count it (the default). Measured with 0.25 (docs/RESULTS.md, session 6): repeated coverage
  // 4-9 points lower, coverage up to 1 point lower with perfect localisation and 3-10 points
  // lower with the noise model, where the floor left to the pass is lost with the pass.
  double edge_defer_band = 0.0;
  // [m] the same band, but only for the parts before the edge pass (0: off). After the pass, with
  // parts_after_edge_pass, the band counts again: what the pass left of it (a pass that got lost
  // or wedged) is then a part's gain, not lost with the pass as with edge_defer_band. Measured
  // with 0.25 (session 24, min-warping, seeds 1-10): repeated coverage 85.1 / 83.7 / 85.7 ->
  // 80.2 / 78.1 / 80.9 % (studio / apartment_a / family), 7-12 % less time, coverage 92.2 / 93.9 /
  // 90.3 -> 92.2 / 92.9 / 90.0 %, 29 of 30 docked (against 30): off, coverage and docking first.
  double first_round_defer_band = 0.0;
  // [m] uncleaned floor of the robot's cleaned map in strips narrower than this is no part's
  // gain (UncleanedSlivers): the lines the estimate's few centimetres leave between lanes and
  // parts, which the port really swept. 0: all counts.
  double min_uncleaned_width = 0.0;
  // With filter.homing_outlier -1 (the homing method's share), a clean run takes at least this
  // share of homing results as unrelated to the pose, whatever the method. The noise model's
  // errors are von Mises, but over hundreds of parts without loop closure a landmark's cloud
  // drifts from where its view was taken, and one result against it then contradicts every
  // particle: with ε = 0 it drags the whole cloud to its edge (hrl_house, noise model, seed 3:
  // one home angle 3.2 rad off the prediction turned the estimate 0.76 rad, and it stayed lost
  // for 100 min, 5.4 m off the dock at the end). Min-warping's own share is 0.05 already.
  double homing_outlier_floor = 0.05;

  template <class V>
  void Visit(V& v) {
    v("max_parts", max_parts, 1, 100000, "safety limit on meander parts per run (300)");
    v("max_sim_time", max_sim_time, 1.0, 1e7, "safety limit of simulated time [s] (6 h)");
    v("homing_outlier_floor", homing_outlier_floor, 0.0, 0.5, "with filter.homing_outlier -1: share of homing results a clean run takes as outliers at least, whatever the method (0.05: a landmark cloud drifted from where its view was taken; the noise model's own share is 0)");
    v("lane_snapshots", lane_snapshots, 2, 100000, "max snapshots per lane in a clean run (200; the §8.2 experiment: 20)");
    v("front_stop", front_stop, 0.0, 2.0, "lanes end this close to the obstacle ahead in a clean run [m] (0.05; §8.3's part: 0.3)");
    v("wall_clearance", wall_clearance, 0.0, 0.5, "body clearance of lanes along walls and of closer last lanes [m] (0.03; 0 = the paper's part)");
    v("part_lanes", part_lanes, 1, 100000, "max lanes per part in a clean run (100; §8.2: 14)");
    v("lane_distance", lane_distance, 0.05, 2.0, "lane distance of a clean run's parts and first-lane offset from border nodes [m] (0.3; the part's lane_distance is for `meander part`)");
    v("wall_lost_distance", wall_lost_distance, 0.0, 100.0, "the first lane from the dock ends after this much travel without the side beams seeing the wall it follows [m] (1; 0: never, as in the paper's part)");
    v("wall_bend_limit", wall_bend_limit, 0.0, 3.2, "a first lane along a wall ends where its range corrections turn the estimate by more than this within part.wall_bend_window in a clean run [rad] (0.3; 0: off, as in the paper's part)");
    v("port_width", port_width, 0.05, 2.0, "suction port width for the belief of what was cleaned [m] (DESIGN.md §5: 0.3)");
    v("belief_extent", belief_extent, 2.0, 500.0, "belief maps cover +- this around the dock [m] (25)");
    v("belief_resolution", belief_resolution, 0.01, 0.5, "2-D planning grid cell [m] (0.05)");
    v("fine_cleaned_resolution", fine_cleaned_resolution, 0.005, 0.5, "cell of the cleaned map sweeps plan on [m] (0.025)");
    v("scan_spacing", scan_spacing, 0.005, 1.0, "travel between occupancy updates on transit [m] (0.05)");
    v("corrections", corrections, "homing corrections on transit paths");
    v("transit_correction_distance", transit_correction_distance, 0.01, 10.0, "homing correction spacing on transit [m] (§3.3: 0.1)");
    v("transit_landmark_radius", transit_landmark_radius, 0.1, 10.0, "landmark search radius on transit [m] (1.0)");
    v("transit_landmark_sectors", transit_landmark_sectors, 1, 16, "landmark sectors on transit (4)");
    v("landmark_sight_lines", landmark_sight_lines, "landmarks only among map nodes in sight in the robot's occupancy map (off)");
    v("sight_landmark_radius", sight_landmark_radius, 0.1, 10.0, "landmark search radius with landmark_sight_lines [m] (1.0)");
    v("part_cross_landmark_radius", part_cross_landmark_radius, 0.0, 10.0,
      "parts' nodes also home against other parts' nodes within this, one per transit sector [m] (1; 0: off)");
    v("max_drops", max_drops, 1, 1000, "failures after which a candidate start is dropped for good (3)");
    v("retry_distance", retry_distance, 0.0, 10.0, "a failed start is retried only from this far away [m] (0.5)");
    v("max_stuck_backups", max_stuck_backups, 0, 1000, "backups along the trail (1, 2, 4, ... m) when nothing is reachable, per part (6)");
    v("max_plan_attempts", max_plan_attempts, 1, 100000, "OMPL queries per decision and margin, best candidates first (1000; 8 bounds a decision to about 1 s, coverage then varies more)");
    v("max_replans", max_replans, 0, 100, "re-plans of a bumped transit before the candidate is dropped (2)");
    v("min_part_gain", min_part_gain, 0.0, 100.0, "a part cleaning less than this drops its start [m^2] (0.05)");
    v("drop_radius", drop_radius, 0.0, 5.0, "candidates this close to a dropped start are skipped [m] (0.15)");
    v("bump_strike_radius", bump_strike_radius, 0.0, 10.0, "a transit stopped by the bumper strikes every start this close to the bump [m] (0.6; 0: its own only)");
    v("backoff", backoff, 0.0, 1.0, "reverse this far after a bump before a transit [m] (0.05)");
    v("extra_lanes", extra_lanes, 0, 1000, "lanes a planned part may run beyond its prediction (100: parts stop at floor already cleaned)");
    v("max_explorations", max_explorations, 0, 100000, "drives to the edge of the known-free floor when nothing is worth a part (30)");
    v("fresh_starts", fresh_starts, 0, 1000, "times per run the failures are forgotten when nothing is left to try (1)");
    v("exploration_reach", exploration_reach, 0.1, 5.0, "an exploration goal has unknown floor this near and is this far from earlier goals [m] (0.5)");
    v("exploration_opening", exploration_opening, 0.0, 2.0, "... and, above 0, that unknown floor not in a gap narrower than this between cells seen occupied, so that the body could pass into it [m] (0: off, any unknown cell counts, a gap in a seen wall too; 0.33: the body's diameter)");
    v("exploration_min_unknown", exploration_min_unknown, 0.0, 5.0, "... and, above 0, that unknown floor somewhere at least this wide (a square this side all unknown), not a line of unseen cells in front of a wall [m] (0: off)");
    v("return_attempts", return_attempts, 1, 1000, "attempts to get home (planned path, else the trail), each after a bump (20)");
    v("return_stuck_attempts", return_stuck_attempts, 1, 1000, "the way home gives up after this many attempts in a row that end within 0.1 m of where they began (5)");
    v("return_retraces", return_retraces, 0, 30, "retraces of the way it came (0.5, 1, 2, ... m) before the trail home when no way home can be planned (7: up to 32 m; before session 21: 3)");
    v("return_plain_plans", return_plain_plans, 0, 1000, "times the way home is planned on the belief alone when its own contacts leave no way (0: never)");
    v("escape_distance", escape_distance, 0.0, 1.0, "a way home bumping before this is wedged: Escape() [m] (0.3)");
    v("escape_repeat_radius", escape_repeat_radius, 0.0, 2.0, "a way home bumping this near an earlier attempt's bump is wedged too [m] (0.15; 0: off)");
    v("escape_run", escape_run, 0.01, 2.0, "a wedged body is out after a drive this long without a bump [m] (0.6)");
    v("escape_recentre", escape_recentre, 0, 1000, "a wedged body moves to the middle of its free space before every this many tries (6; 0: never)");
    v("escape_tries", escape_tries, 1, 1000, "headings a wedged body tries, each driven until a bump or escape_run (150)");
    v("return_time", return_time, 0.0, 1e6, "the way home may run this long beyond max_sim_time [s] (1800)");
    v("dock_homing", dock_homing, "the last metres home by visual homing on the view stored at the dock (on)");
    v("dock_homing_step", dock_homing_step, 0.01, 1.0, "step along the home vector when homing on the dock view [m] (0.1)");
    v("dock_homing_steps", dock_homing_steps, 0, 10000, "at most this many homing steps to the dock view (40)");
    v("dock_homing_radius", dock_homing_radius, 0.0, 100.0, "home on the dock view when the estimate is this near the dock [m] (1)");
    v("map_correction", map_correction, "on the way (transits, sweeps, edge pass) the filter also corrects range readings against the robot's own occupancy map (on; not in the paper)");
    v("map_correction_parts", map_correction_parts, "with map_correction, also at the map nodes of parts (off)");
    v("map_correction_spacing", map_correction_spacing, 0.01, 10.0, "travel between corrections against the map [m] (0.2)");
    v("map_field_refresh", map_field_refresh, 0.1, 1000.0, "travel after which the map's likelihood field is rebuilt [m] (2; and after every part)");
    v("trail_home", trail_home, "when no transit home can be planned, drive the estimated path back to the dock (on)");
    v("contacts_in_candidates", contacts_in_candidates, "bumper contacts are obstacles for the next part's candidates, not for transit (on)");
    v("mark_contacts", mark_contacts, "a bump marks the contact ahead on the body's rim as occupied (off: fewer collisions, less coverage)");
    v("wall_lanes", wall_lanes, "first lanes along walls use range-sensor correction against the wall (on)");
    v("free_floor_always", free_floor_always, "free-floor candidates compete at every decision, not only as a fallback");
    v("room_first", room_first, "candidates in the robot's room (rooms of the belief) before any elsewhere (off)");
    v("tight_margin", tight_margin, -0.15, 0.5, "transit margin when nothing is reachable with transit.margin [m] (-0.04)");
    v("sweeps", sweeps, "sweep up the floor the parts left (along walls, corners, passages) before going home (on)");
    v("max_sweeps", max_sweeps, 0, 100000, "sweeps per run at most (400)");
    v("local_sweeps", local_sweeps, 0, 1000, "sweeps after each part of the floor it left beside it (0: off)");
    v("local_sweep_approach", local_sweep_approach, 0.0, 10.0, "a sweep after a part starts at most this far away [m] (0.5)");
    v("local_sweep_gain", local_sweep_gain, 0.0, 100.0, "a sweep after a part cleans at least this [m^2] (0.2)");
    v("max_fruitless_sweeps", max_fruitless_sweeps, 1, 100000, "sweeping ends after this many sweeps in a row that clean less than sweep.min_gain (6)");
    v("hug_edges", hug_edges, "on sweeps the side beams pull the body close to walls seen parallel (on)");
    v("edge_clearance", edge_clearance, 0.0, 0.3, "body clearance to the wall when hugging edges on sweeps [m] (0.01)");
    v("hug_recoveries", hug_recoveries, 0, 1000, "bumps against a hugged wall a sweep goes on from, 3 cm further off (0: off; 4 cleaned a little more but led the body under chairs it could not leave)");
    v("edge_reach", edge_reach, 0.0, 0.5, "largest sideways shift off the sweep path toward a wall [m] (0.12)");
    v("sweep_bump_radius", sweep_bump_radius, 0.0, 5.0, "a sweep the bumper stopped leaves its uncleaned targets this near [m] (0.4)");
    v("edge_trail_reach", edge_trail_reach, 0.0, 2.0, "the final sweeps leave the wall band this near the edge pass's trail [m] (0.35; 0: off)");
    v("edge_trail_band", edge_trail_band, 0.0, 1.0, "the wall band edge_trail_reach leaves: floor this near a cell seen occupied [m] (0.1)");
    v("sweep_lookahead", sweep_lookahead, 0.02, 2.0, "pure-pursuit look-ahead on sweep paths [m] (0.1)");
    v("calibrate_wheels", calibrate_wheels, "the filter learns the wheels' differential scale error from its corrections (on)");
    v("edge_pass", edge_pass, "after the parts, follow the walls from the dock round the apartment and back (on)");
    v("edge_pass_length", edge_pass_length, 0.0, 1e5, "the edge pass ends after this much at the latest [m] (400)");
    v("edge_pass_bumps", edge_pass_bumps, 0, 100000, "the edge pass ends after this many bumps (80)");
    v("edge_loop_radius", edge_loop_radius, 0.01, 10.0, "the edge pass ends when back this near its start [m] (0.3)");
    v("edge_loop_departure", edge_loop_departure, 0.0, 100.0, "... after having been this far from it [m] (1)");
    v("edge_loop_overlap", edge_loop_overlap, 0.0, 100.0, "... and on this far past it [m] (0.6)");
    v("edge_stuck_bumps", edge_stuck_bumps, 1, 100000, "bumps within edge_stuck_distance that mean the edge pass is wedged (6)");
    v("edge_defer_band", edge_defer_band, 0.0, 1.0, "with the edge pass, floor this near an obstacle is no part's gain [m] (0: counted, the default; 0.25 repeats less, misses more)");
    v("first_round_defer_band", first_round_defer_band, 0.0, 1.0, "with the edge pass, floor this near an obstacle is no gain of the parts before the pass; after it, it counts again [m] (0: off)");
    v("min_uncleaned_width", min_uncleaned_width, 0.0, 2.0, "uncleaned floor in strips narrower than this is no part's gain [m] (0: all counts)");
    v("edge_map_updates", edge_map_updates, "the edge pass writes its range scans into the occupancy map (on)");
    v("edge_homing", edge_homing, "homing corrections on the edge pass (off: only measured, for the lost test and the relocalization)");
    v("edge_lost_disagreement", edge_lost_disagreement, 0.0, 3.2, "mean homing compass disagreement (each clipped at 0.5) that ends the edge pass as lost [rad] (0.4)");
    v("edge_stuck_distance", edge_stuck_distance, 0.0, 100.0, "travel within which edge_stuck_bumps mean wedged [m] (0.3)");
    v("edge_cage_bumps", edge_cage_bumps, 0, 100000, "bumps all within edge_cage_radius of their mean that mean the edge pass is caged: escape (20; 0: off)");
    v("edge_cage_radius", edge_cage_radius, 0.0, 5.0, "... radius [m] (0.2)");
    v("edge_wedges", edge_wedges, 1, 1000, "the edge pass ends at this many wedges; before, it backs out and goes round (4)");
    v("edge_wedge_retreat", edge_wedge_retreat, 0.0, 5.0, "backed out along the trail when wedged [m] (0.4)");
    v("edge_bypass_offset", edge_bypass_offset, 0.0, 1.0, "after a wedge the wall is followed this much further off [m] (0.15)");
    v("edge_bypass_length", edge_bypass_length, 0.0, 20.0, "... for this far [m] (1)");
    v("edge_reverse", edge_reverse, "an edge pass that ended wedged is followed by one from the dock the other way round, up to the first one's trail (on)");
    v("island_passes", island_passes, 0, 1000, "after the edge pass, passes round at most this many walls and furniture it never went round, nearest first (8; 0: off)");
    v("island_min_rim", island_min_rim, 0.1, 100.0, "an island for island_passes has a rim at least this long [m] (1.5: not legs and posts)");
    v("first_round_min_gain", first_round_min_gain, 0.0, 1000.0, "with the edge pass and parts_after_edge_pass: before the pass only parts worth this much, the small ones after it [m^2] (0: objective.min_gain, no split)");
    v("edge_wall_axes", edge_wall_axes, "on the edge pass, straight walls beside the body heading near the dock wall's axes correct the estimate as lines along those axes (off; assumes walls at right angles)");
    v("edge_axes_tolerance", edge_axes_tolerance, 0.01, 0.7, "edge_wall_axes: the estimate heads this near an axis [rad] (0.2)");
    v("edge_map_correction", edge_map_correction, "with map_correction, also on the edge pass (on)");
    v("edge_k_odo", edge_k_odo, -1.0, 1.0, "k_odo of the prediction on the edge passes (-1: the filter's)");
    v("edge_loop_closure", edge_loop_closure, "close the edge pass's loop by its views of the start stretch and redraw the pass at the corrected poses (off)");
    v("edge_pass_first", edge_pass_first, "the edge pass right after part 0, before the other parts (off: after them)");
    v("cell_tour", cell_tour, "with edge_pass_first: then the belief's uncleaned floor as boustrophedon cells, one part each, in a planned order (off)");
    v("cell_edge_strip", cell_edge_strip, 0.0, 2.0, "with cell_tour: a strip this wide beside a cell's lanes gets a lane [m] (0.1)");
    v("edge_nodes", edge_nodes, "the wall loops store map nodes along their trail, one lane per loop (off; --planner planned: on)");
    v("cell_replans", cell_replans, 0, 10000, "with cell_tour: how often the rest of the tour is planned again after a discrepancy (30)");
    v("cell_clearance_cells", cell_clearance_cells, 0.0, 10.0, "with cell_tour: lane centres keep radius + lane_margin + this many belief cells from obstacles (1.41)");
    v("cell_min_lane", cell_min_lane, 0.0, 10.0, "with cell_tour: extra lanes shorter than this are left out [m] (0.1)");
    v("parts_after_cells", parts_after_cells, "after the cell tour, the usual candidates for what it left (on; false: the sweeps only)");
    v("first_part_lanes", first_part_lanes, 0, 100000, "lanes of part 0 from the dock (0: part_lanes)");
    v("parts_after_edge_pass", parts_after_edge_pass, "after the edge pass, parts again on the floor it has scanned (rooms the parts never entered) before the sweeps (on)");
    v("free_floor_fallback", free_floor_fallback, "first lanes anywhere on known-free uncleaned floor when no border candidate is worth a part (on)");
  }
};

// Everything the upper layer needs, gathered (the app fills it from its configuration).
struct ApartmentCleanerConfig {
  RobotGeometry robot;
  meander::MeanderPartOptions part;
  control::LaneControllerOptions controller;
  occupancy::OccupancyMapOptions occupancy;
  TransitPlannerOptions transit;
  PartCandidateOptions candidates;
  AreaVsTransitOptions objective;
  GainTrustOptions gain_trust;
  PathFollowerOptions follower;
  LeftoverSweepOptions sweep;
  WallFollowerOptions wall_follower;
  localization::WheelCalibrationOptions wheel_calibration;
  RelocalizationOptions relocalization;
  StartStretchOptions loop_closure;
  RoomSegmentationOptions rooms;
  CoveragePlannerOptions coverage_plan;
  ApartmentCleanerOptions cleaner;
};

enum class CleanerMode { kPart, kTransit, kEdge, kSweep, kReturn, kDone };
const char* ToString(CleanerMode m);
// What a transit (CleanerMode::kTransit) is for: the evaluation adds up the path by purpose, so
// that a user sees where the floor is driven over again.
enum class TransitPurpose {
  kNone,
  kToPart,       // to the next part's start
  kToSweep,      // to a sweep's start
  kExploration,  // to the edge of the known-free floor, when nothing is worth a part
  kBackup,       // back along the trail, when nothing worth a part can be reached
  kToEdgePass,   // to the dock, where the edge pass begins
  kRetreat,      // out of a wedge (after an edge pass or a sweep got stuck)
};
const char* ToString(TransitPurpose p);

struct CleanerStatus {
  CleanerMode mode = CleanerMode::kPart;
  TransitPurpose transit = TransitPurpose::kNone;  // with mode kTransit
  int part = 0;                 // current (or last) part id
  int parts_done = 0;
  SimTime time = 0.0;           // [s]
  double belief_cleaned_m2 = 0.0;  // [m^2] by the robot's own account
};

struct PartRecord {
  int part_id = 0;
  int parent = -1;              // the part it adjoins (-1: the dock part)
  std::string border;           // which border of the parent
  std::string end;              // why it ended
  int lanes = 0;
  int nodes = 0;
  double predicted_gain_m2 = 0.0;
  double belief_gain_m2 = 0.0;  // what the belief says it cleaned
  double gain_trust = 1.0;      // the planner's trust in its kind's predicted gains when it chose the part (gain_trust.hpp)
  meander::PartEnd why = meander::PartEnd::kNone;  // `end` as the part gave it
  int short_lanes = 0;          // planned parts: lanes an obstacle ended before their planned end
};

// Why the executor of a coverage plan planned the rest again.
enum class PlanDeviation {
  kNone,           // the plan was driven to its end (or time ran out)
  kTransitFailed,  // the way to a cell's first lane did not get there
  kPartCut,        // a cell's part ended before its last planned lane (a switch blocked, a bump)
  kShortLanes,     // an obstacle the belief did not have ended lanes before their planned end
};
const char* ToString(PlanDeviation d);

// One coverage plan and what was done against it (the cell tour, cleaner.cell_tour).
struct PlanRecord {
  SimTime time = 0.0;           // [s] when it was planned
  double wall_seconds = 0.0;    // planning time (not in the byte-identical outputs)
  int rooms = 0;
  int cells = 0;                // cells on the tour
  int unreachable_cells = 0;
  int unadjoined_steps = 0;     // tour steps whose first lane no map node borders (§10.1)
  double open_m2 = 0.0;         // [m^2] the floor the plan may sweep
  double tour_length_m = 0.0;   // [m] the ways between cells
  double lane_length_m = 0.0;   // [m]
  int steps_done = 0;           // cells driven before it ended or was planned again
  int steps_skipped = 0;        // cells found cleaned by then, or their first lane blocked
  PlanDeviation deviation = PlanDeviation::kNone;
};

// What the planner saw and chose at one decision, for a caller that wants to look (pictures of
// each decision: `meander clean --decisions DIR`). Pointers are valid during the callback only.
struct DecisionSnapshot {
  int index = 0;                                  // decision number in the run
  SimTime time = 0.0;                             // [s]
  Pose2 estimate;                                 // where the robot believes it is
  const occupancy::OccupancyGrid2D* belief = nullptr;
  const occupancy::PortCoverage* cleaned = nullptr;
  const std::vector<RankedCandidate>* ranked = nullptr;  // best first (the last generation asked)
  const RankedCandidate* chosen = nullptr;        // nullptr: none
  const std::vector<Eigen::Vector2d>* path = nullptr;  // the transit planned to it, or nullptr
};

// How the edge pass went (by the robot's own account).
struct EdgePassRecord {
  double length_m = 0.0;  // [m] driven along walls (odometry)
  int bumps = 0;
  int wedges = 0;  // times wedged; the pass backed out and went round, or ended at the last
  std::string end = "not run";  // loop_closed, lost, wedged, bumps, length, time, no_way_to_dock, no_wall
  // The pass the other way round after a wedge (ApartmentCleanerOptions::edge_reverse); its end
  // may also be met_trail (it reached the first pass's trail).
  double reverse_length_m = 0.0;
  int reverse_bumps = 0;
  int reverse_wedges = 0;
  std::string reverse_end = "not run";
  // Parts run after the pass on the floor it scanned (ApartmentCleanerOptions::parts_after_edge_pass;
  // with edge_pass_first, every part but part 0); -1: that round did not run.
  int parts_after = -1;
  // The passes round islands the first passes never went round (ApartmentCleanerOptions::island_passes).
  int islands = -1;  // -1: not run
  int island_closed = 0;  // of them, loops that closed
  double island_length_m = 0.0;
  int island_bumps = 0;
  double parts_after_gain_m2 = 0.0;  // [m^2] what they cleaned by the robot's account
  // The loop closure by the start stretch's views (ApartmentCleanerOptions::edge_loop_closure).
  LoopClosureRecord loop_closure;
};

// How the final sweeps over the leftovers went (by the robot's own account; SweepUp after the
// edge pass, not the local sweeps between parts).
struct SweepRecord {
  int sweeps = 0;              // sweeps planned and started
  int fruitless = 0;           // of them, cleaning less than sweep.min_gain
  double planned_m2 = 0.0;     // [m^2] the plans' gain, by the disk model
  double cleaned_m2 = 0.0;     // [m^2] what the robot's cleaned map gained over the sweeps
  double abandoned_m2 = 0.0;   // [m^2] target floor given up (one belief cell per abandoned target)
  // Why sweeping ended: fruitless (max_fruitless_sweeps in a row), nothing_left (no plan worth
  // sweep.min_gain), max_sweeps, time, or not run.
  std::string end = "not run";
};

struct DecisionRecord {
  double wall_seconds = 0.0;        // generation + ranking + OMPL for this decision
  double ompl_seconds = 0.0;
  int candidates = 0;
  int ranked = 0;
  int plans_failed = 0;
  bool chosen = false;
};

// The part id of the map nodes the wall loops store (ApartmentCleanerOptions::edge_nodes).
inline constexpr int kWallTrailPart = 1000000;

class ApartmentCleaner {
 public:
  // A transit path on a footprint checker from one point to another (full margin, else tight).
  using PlanTo = std::function<TransitResult(const FootprintChecker&, const Eigen::Vector2d&, const Eigen::Vector2d&)>;

  // All references must outlive the cleaner. The filter starts at the dock (§3.1); seed drives the
  // planner's own random stream (transit queries).
  ApartmentCleaner(const ApartmentCleanerConfig& config, control::RobotInterface& robot,
                   localization::ParticleFilter& filter, topomap::TopoMetricMap& map,
                   topomap::LandmarkSelector& landmarks, homing::HomingMethod& homing, uint64_t seed);
  ~ApartmentCleaner();
  ApartmentCleaner(const ApartmentCleaner&) = delete;
  ApartmentCleaner& operator=(const ApartmentCleaner&) = delete;

  // Called after every planner decision (may be left empty).
  void SetDecisionObserver(std::function<void(const DecisionSnapshot&)> observer) { observer_ = std::move(observer); }

  // Runs the whole cleaning; on_cycle (may be empty) after every control cycle.
  void Run(const std::function<void(const CleanerStatus&)>& on_cycle);

  const occupancy::OccupancyMap& occupancy() const { return occupancy_; }
  // The current 2-D view of the occupancy map (planning grid).
  occupancy::OccupancyGrid2D BeliefGrid() const;
  // The occupancy map's 2-D view at the planning resolution over the body's height band.
  occupancy::ProjectionOptions BeliefProjection() const;
  const occupancy::PortCoverage& belief_cleaned() const { return *cleaned_; }
  const std::vector<Pose2>& estimated_path() const { return estimated_path_; }
  const std::vector<PartRecord>& parts() const { return parts_; }
  const std::vector<DecisionRecord>& decisions() const { return decisions_; }
  double transit_length() const { return transit_length_; }  // [m] estimated, transit and return
  bool returned_home() const { return return_end_ == "arrived"; }
  // How the way home at the end ended: "arrived" (by the estimate), "stuck" (return_stuck_attempts
  // attempts in a row without progress), "no_path" (no planned path and no trail to follow),
  // "attempts" (return_attempts used up), "time" (return_time used up); "" before it began.
  const std::string& return_end() const { return return_end_; }
  int transit_bumps() const { return transit_bumps_; }
  const EdgePassRecord& edge_pass() const { return edge_pass_; }
  const SweepRecord& sweeps() const { return sweeps_; }
  // The run's stages in order, with what each took (planner/mission.hpp).
  const std::vector<StageRecord>& stages() const { return stage_records_; }
  // Whole-map place searches run on the way (RelocalizationOptions), and how many moved the cloud.
  const std::vector<RelocalizationRecord>& relocalization_records() const { return relocalization_records_; }
  // The coverage plans of the cell tour (cleaner.cell_tour): the first as planned (plan.png), and
  // a record of it and of every replan.
  const std::optional<CoveragePlan>& first_plan() const { return first_plan_; }
  const std::vector<PlanRecord>& plan_records() const { return plan_records_; }
  const CleanerStatus& status() const { return status_; }

 private:
  void SetMode(CleanerMode m) {
    status_.mode = m;
    status_.transit = TransitPurpose::kNone;
  }
  void SetTransit(TransitPurpose p) {
    status_.mode = CleanerMode::kTransit;
    status_.transit = p;
  }
  void Cycle(const std::function<void(const CleanerStatus&)>& on_cycle);
  void AbsorbNewNodes();
  void NoteEstimate();
  // max_lanes > 0 caps the part's lanes.
  bool RunPart(const meander::PartSpec& spec, const std::function<void(const CleanerStatus&)>& on_cycle,
               PartRecord record, int max_lanes);
  // Drives a planned path; false when the bumper fired. follower: other options than the
  // transit's (sweeps); is_transit: the length counts as transit.
  bool Follow(const std::vector<Eigen::Vector2d>& path, std::optional<double> heading,
              const std::function<void(const CleanerStatus&)>& on_cycle, const PathFollowerOptions* follower = nullptr,
              bool is_transit = true, bool hug_edges = false);
  // The sideways shift that brings the body to edge_clearance from a wall beside it (side beams),
  // given the current shift and the body's offset from the path; decays without such a wall.
  double EdgeShift(const RangeScan& scan, double shift, double offset) const;
  // The belief grid with the bumper contacts since index `first` marked occupied.
  occupancy::OccupancyGrid2D WithContacts(occupancy::OccupancyGrid2D grid, size_t first) const;
  // The last `length` metres of the estimated path, backwards, past the stretches earlier
  // retraces drove (RetraceTrail): the way the body just came.
  RetracePath Retrace(double length) const;
  // Follows a Retrace path and notes the stretch driven as a retrace (retrace_spans_).
  bool FollowRetrace(const RetracePath& back, const std::function<void(const CleanerStatus&)>& on_cycle,
                     const PathFollowerOptions* options);
  // The estimated path back toward the dock (TrailHome), cut after `length` metres.
  std::vector<Eigen::Vector2d> TrailBack(double length) const;
  // Adjoining parts (§10.1), one planner decision after another, until no candidate is worth
  // one (or time runs out); between decisions, explorations and backups when nothing is.
  // min_gain [m^2]: the smallest gain worth a part in this round (objective.min_gain, or
  // cleaner.first_round_min_gain before the edge pass); defer_band [m]: floor this near a belief
  // obstacle is no part's gain in this round (0: all counts).
  void CleanParts(const TransitPlanner& transit, const TransitPlanner& tight_transit, const PlanTo& plan_to,
                  const std::function<void(const CleanerStatus&)>& on_cycle, double min_gain, double defer_band);
  // cleaner.cell_tour: the uncleaned floor inside the belief's walls planned as rooms, cells and
  // a tour (planner/coverage_planner), each cell one part that drives the planned lanes; where
  // the floor and the plan disagree, the rest is planned again on the belief as it is then.
  void CleanCells(const PlanTo& plan_to, const std::function<void(const CleanerStatus&)>& on_cycle);
  // Drives the planned transit to a chosen candidate's start (re-planned round what it bumps
  // into) and runs the part there; false when the start was not reached (it is dropped).
  // planned: the part drives the candidate's predicted lanes as planned (PartSpec::planned_lanes).
  bool GoAndRunPart(const PartCandidate& cand, const TransitResult& plan, const PlanTo& plan_to, double gain_trust,
                    const std::function<void(const CleanerStatus&)>& on_cycle, bool planned = false);
  // Sweeps up what the parts left, until nothing worth a sweep remains (or time runs out).
  // local: between parts, only sweeps starting within local_sweep_approach (at most local_sweeps).
  void SweepUp(const PlanTo& plan_to,
               const std::function<void(const CleanerStatus&)>& on_cycle, bool local = false);
  bool OutOfTime() const;
  // To the dock: planned paths around what the way bumped into, retraces out of tight corners,
  // the trail home (return_attempts). How it ended, in return_end()'s words ("arrived": there by
  // its own estimate).
  std::string DriveToDock(const PlanTo& plan_to, const std::function<void(const CleanerStatus&)>& on_cycle);
  // The edge pass (edge_pass): to the dock, then along the walls until the loop closes. reverse:
  // the pass the other way round after a wedge (edge_reverse), from the dock facing away from
  // the first pass's heading, until it meets the first pass's trail.
  // The wall loop of the edge pass and the island passes: follows the wall on `side` from where
  // the body stands until back within edge_loop_radius of the start after `departure` [m] away
  // (and edge_loop_overlap on), at a point of `meet`, or at a limit (max_length [m],
  // edge_pass_bumps, the edge_wedges-th wedge, a lost estimate). trail (may be null): the
  // estimated positions every 0.1 m are appended.
  struct WallLoopResult {
    double travelled = 0.0;  // [m]
    int bumps = 0;
    int wedges = 0;
    std::string end;  // as EdgePassRecord::end
    LoopClosureRecord loop_closure;  // by views (close_by_views)
  };
  // close_by_views: the loop closure by the start stretch's views (edge_loop_closure).
  WallLoopResult FollowWallLoop(WallSide side, double departure, double max_length,
                                const std::vector<Eigen::Vector2d>& meet, std::vector<Eigen::Vector2d>* trail,
                                const std::function<void(const CleanerStatus&)>& on_cycle,
                                bool close_by_views = false);
  // The edge pass's loop closure: what the pass draws into the robot's maps from here on is
  // logged (BeginPassLog), and at a match of its start stretch (CloseLoopAt) the maps go back to
  // their state at the pass's start and the pass is drawn again at the corrected poses; the
  // trail (may be null) is rebuilt from index trail_begin, the filter's cloud moved.
  void BeginPassLog();
  void CloseLoopAt(const StretchMatch& match, std::vector<Eigen::Vector2d>* trail, size_t trail_begin);
  // Passes round the islands of the belief no wall loop went round yet (island_passes).
  void IslandPasses(const PlanTo& plan_to, const std::function<void(const CleanerStatus&)>& on_cycle);
  void EdgePass(const PlanTo& plan_to,
                const std::function<void(const CleanerStatus&)>& on_cycle, bool reverse = false);
  // After a motion of the body: occupancy scans every scan_spacing, homing corrections against
  // the map nodes around the estimate every transit_correction_distance (transits, edge pass).
  void UpdateOnTheWay(double moved, double* since_scan, double* since_correction);
  // The correction against the robot's own map (map_correction) with this scan, when due.
  void CorrectAgainstMap(const RangeScan& scan);
  // Wedged: turns to escape_tries headings in turn and drives each until it bumps or has run
  // escape_run; stops at the first that did not bump (bumped_ says whether every one did).
  void Escape(const std::function<void(const CleanerStatus&)>& on_cycle);
  // Turns on the spot toward `heading` (estimate) until within `tolerance` [rad], for at most
  // `max_cycles` cycles; stop_at_time_limit: also stops when the time is up.
  void TurnOnSpotTo(double heading, double tolerance, int max_cycles, bool stop_at_time_limit,
                    const std::function<void(const CleanerStatus&)>& on_cycle);
  // Reverses `backoff` metres (after the bumper fired): the body leaves the contact.
  void BackOff(const std::function<void(const CleanerStatus&)>& on_cycle);
  // The last metres home by visual homing on the view stored at the dock (map node 0).
  void HomeToDockView(const std::function<void(const CleanerStatus&)>& on_cycle);
  // Marks the bumper contact (bearing of the motion in the body frame: 0 forward, pi backward).
  void MarkContact(double bearing);
  // The estimated path from here back to the dock, loops cut short.
  std::vector<Eigen::Vector2d> TrailHome() const;
  // The nearest reachable known-free point with unknown floor near it, not near an earlier goal.
  std::optional<Eigen::Vector2d> ExplorationGoal(const occupancy::OccupancyGrid2D& grid, const FootprintChecker& checker,
                                                 const TransitCostMap& costs, const Eigen::Vector2d& from) const;
  std::vector<PlannerPart> PlannerParts() const;
  // from_here = false: only whether it is dropped for good (not merely from where the robot is).
  bool Dropped(const PartCandidate& c, bool from_here = true) const;

  ApartmentCleanerConfig config_;
  control::RobotInterface& robot_;
  localization::ParticleFilter& filter_;
  topomap::TopoMetricMap& map_;
  topomap::LandmarkSelector& landmarks_;
  homing::HomingMethod& homing_;
  Rng rng_;
  occupancy::OccupancyMap occupancy_;
  std::unique_ptr<occupancy::PortCoverage> cleaned_;
  std::unique_ptr<occupancy::PortCoverage> fine_cleaned_;  // the same at fine_cleaned_resolution (sweeps)
  std::vector<Pose2> estimated_path_;
  std::vector<PartRecord> parts_;
  std::vector<PartGainOutcome> outcomes_;  // the parts candidates proposed: predicted and realised gain
  std::vector<DecisionRecord> decisions_;
  struct DroppedStart {
    Pose2 start;           // the candidate's start
    Eigen::Vector2d from;  // where the robot was when it failed
    int strikes = 1;
  };
  void Drop(const Pose2& start, int strikes);
  std::vector<DroppedStart> dropped_;
  std::vector<Eigen::Vector2d> bumped_transits_;  // where transits ended at the bumper (estimate)
  int stuck_ = 0;  // trail backups since the last part
  std::vector<Eigen::Vector2d> contacts_;  // bumper contacts at the estimate (candidates, re-plans, sweeps)
  double time_limit_ = 0.0;  // [s] max_sim_time, and return_time more for the way home
  std::vector<Eigen::Vector2d> explored_;  // exploration goals so far
  std::vector<Eigen::Vector2d> abandoned_;  // sweep targets that sweeps did not get
  PathFollowerOptions close_follower_;      // sweeps and the way back (Retrace): sweep_lookahead
  int explorations_ = 0;
  int fresh_starts_ = 0;
  int next_part_id_ = 1;            // part 0 runs from the dock
  Pose2 dock_;
  Pose2 last_mark_;
  int absorbed_nodes_ = 0;
  double transit_length_ = 0.0;
  std::string return_end_;  // the way home at the end (return_end())
  std::vector<StageRecord> stage_records_;
  int transit_bumps_ = 0;
  std::shared_ptr<const localization::LikelihoodField> field_;  // of the occupancy map (map_correction)
  // Sight lines to landmarks (landmark_sight_lines) on the occupancy map's 2-D view, projected
  // again after every metre of travel or ten map nodes.
  bool LandmarkInSight(const Eigen::Vector2d& from, const Eigen::Vector2d& to);
  std::vector<int> LandmarksInSight(const Eigen::Vector2d& position, double radius, int sectors);
  std::unique_ptr<occupancy::OccupancyGrid2D> sight_grid_;
  double sight_grid_travel_ = 0.0;
  size_t sight_grid_nodes_ = 0;
  double since_field_ = 0.0, since_map_correction_ = 0.0;  // [m] travel on the way
  size_t field_parts_ = 0;  // parts run when field_ was built
  double compass_disagreement_ = 0.0;  // [rad] running mean |measured - predicted compass| on the way
  // Relocalization: the homing results on the way, the travel so far, where the last search was.
  void MaybeRelocalize();
  HomingValidityWindow homing_validity_;
  double way_travelled_ = 0.0;                 // [m] on transits, sweeps and the edge pass
  double last_search_at_ = -1e9;               // [m] way_travelled_ at the last search
  double search_spacing_now_;                  // [m] search_spacing, doubled after each fruitless search
  std::vector<RelocalizationRecord> relocalization_records_;
  // What the edge pass drew since BeginPassLog, in order, at the estimate of the time.
  struct PassDrawing {
    enum class Kind { kScan, kTraversed, kContact };
    Kind kind;
    size_t path_index;        // estimated_path_ index of the pose it goes with
    Pose2 pose;               // the estimate (kScan) or the point (kTraversed, kContact: x, y)
    RangeScan scan;           // kScan
  };
  struct PassLog {
    size_t path_begin = 0;      // estimated_path_ index of the pass's first pose
    size_t contacts_begin = 0;  // contacts_ index
    std::vector<PassDrawing> drawings;
    std::vector<size_t> contact_path_index;  // per contacts_ entry from contacts_begin
    occupancy::OccupancyMap occupancy_before;
    std::unique_ptr<occupancy::PortCoverage> cleaned_before, fine_cleaned_before;
  };
  std::unique_ptr<PassLog> pass_log_;  // null: nothing logged
  EdgePassRecord edge_pass_;
  std::optional<CoveragePlan> first_plan_;
  std::vector<PlanRecord> plan_records_;
  std::vector<Eigen::Vector2d> failed_cell_starts_;
  int wall_loops_ = 0;                                   // lane ids of the wall loops' nodes (edge_nodes)
  std::vector<std::pair<int, size_t>> pass_nodes_;       // (node id, estimated_path_ index) stored by the current pass  // first-lane starts of planned cells the transit did not reach
  std::vector<RetraceSpan> retrace_spans_;  // stretches of estimated_path_ driven as retraces
  SweepRecord sweeps_;  // the final sweeps (both runs of SweepUp after an edge pass add up)
  std::vector<Eigen::Vector2d> edge_trail_;  // the first edge pass's estimated path, every 0.1 m
  std::vector<Eigen::Vector2d> wall_trails_;  // every wall loop's estimated path (edge, reverse, islands)
  bool bumped_ = false;  // the last motion ended at the bumper
  CleanerStatus status_;
  std::function<void(const DecisionSnapshot&)> observer_;
};

}  // namespace meander::planner
