// Rooms of hand-made belief maps: doors between rooms part them, furniture and nooks inside a
// room do not.

#include "meander/planner/room_segmentation.hpp"

#include "meander/planner/part_ranking.hpp"

#include <gtest/gtest.h>

#include "testing/belief_maps.hpp"

namespace meander::planner {
namespace {

using occupancy::CellState;
using testing::AddRoom;
using testing::MakeBelief;
using testing::SetRect;

// Two rooms side by side, [0, w] and [w + 0.1, 2w + 0.1] x [0, h], the wall between them with a
// door of `door` m in its middle.
occupancy::OccupancyGrid2D TwoRooms(double w, double h, double door) {
  occupancy::OccupancyGrid2D g = MakeBelief(-0.5, -0.5, 2 * w + 0.6, h + 0.5, 0.05, CellState::kUnknown);
  AddRoom(g, {0.0, 0.0}, {w, h});
  AddRoom(g, {w + 0.1, 0.0}, {2 * w + 0.1, h});
  SetRect(g, {w - 0.01, 0.5 * (h - door)}, {w + 0.11, 0.5 * (h + door)}, CellState::kFree);
  return g;
}

TEST(SegmentRooms, ADoorPartsTwoRooms) {
  for (const double door : {0.8, 1.2}) {
    const RoomMap rooms = SegmentRooms(TwoRooms(3.0, 3.0, door));
    EXPECT_EQ(rooms.rooms, 2) << "door " << door;
    const int left = rooms.RoomAt({1.5, 1.5}), right = rooms.RoomAt({4.6, 1.5});
    EXPECT_GE(left, 0);
    EXPECT_GE(right, 0);
    EXPECT_NE(left, right) << "door " << door;
    // Each room whole: its corners and the floor along its walls are its own.
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(0.05, 0.05), Eigen::Vector2d(2.95, 2.95), Eigen::Vector2d(2.9, 0.3)})
      EXPECT_EQ(rooms.RoomAt(p), left) << p.transpose() << ", door " << door;
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(6.05, 0.05), Eigen::Vector2d(3.2, 2.95)})
      EXPECT_EQ(rooms.RoomAt(p), right) << p.transpose() << ", door " << door;
  }
}

TEST(SegmentRooms, AnOpeningAsWideAsTheRoomIsNoDoor) {
  // The wall between the two rooms gone but for 0.3 m at each end: one room of 6 m x 3 m.
  const RoomMap rooms = SegmentRooms(TwoRooms(3.0, 3.0, 2.4));
  EXPECT_EQ(rooms.rooms, 1);
}

TEST(SegmentRooms, FurnitureAndANookStayInTheirRoom) {
  occupancy::OccupancyGrid2D g = MakeBelief(-0.5, -0.5, 4.5, 4.5, 0.05, CellState::kUnknown);
  AddRoom(g, {0.0, 0.0}, {4.0, 4.0});
  // A table in the middle (the floor a ring round it) and a wardrobe that makes a 0.6 m nook
  // between itself and the wall.
  SetRect(g, {1.5, 1.5}, {2.5, 2.5}, CellState::kOccupied);
  SetRect(g, {0.6, 3.3}, {1.4, 4.0}, CellState::kOccupied);
  const RoomMap rooms = SegmentRooms(g);
  EXPECT_EQ(rooms.rooms, 1);
  EXPECT_EQ(rooms.RoomAt({0.3, 3.8}), 0);  // in the nook
  EXPECT_EQ(rooms.RoomAt({2.0, 2.0}), -1);  // under the table's footprint: not free
}

TEST(SegmentRooms, AHallWithTwoDoorsIsARoomOfItsOwn) {
  // Two 3 m x 3 m rooms above a 1.2 m x 6.1 m hall, each with a 0.8 m door into it.
  occupancy::OccupancyGrid2D g = MakeBelief(-0.5, -0.5, 6.6, 5.0, 0.05, CellState::kUnknown);
  AddRoom(g, {0.0, 0.0}, {6.1, 1.2});
  AddRoom(g, {0.0, 1.3}, {3.0, 4.3});
  AddRoom(g, {3.1, 1.3}, {6.1, 4.3});
  SetRect(g, {1.1, 1.19}, {1.9, 1.31}, CellState::kFree);
  SetRect(g, {4.2, 1.19}, {5.0, 1.31}, CellState::kFree);
  const RoomMap rooms = SegmentRooms(g);
  EXPECT_EQ(rooms.rooms, 3);
  const int hall = rooms.RoomAt({3.0, 0.6}), a = rooms.RoomAt({1.5, 2.8}), b = rooms.RoomAt({4.6, 2.8});
  EXPECT_NE(hall, a);
  EXPECT_NE(hall, b);
  EXPECT_NE(a, b);
}

TEST(SegmentRooms, NothingKnownFreeIsNoRoom) {
  const RoomMap rooms = SegmentRooms(MakeBelief(0.0, 0.0, 2.0, 2.0, 0.05, CellState::kUnknown));
  EXPECT_EQ(rooms.rooms, 0);
  EXPECT_EQ(rooms.RoomAt({1.0, 1.0}), -1);
}

TEST(PutRobotsRoomFirst, TheRobotsRoomGoesFirstEachGroupInItsOrder) {
  const RoomMap rooms = SegmentRooms(TwoRooms(3.0, 3.0, 0.8));
  // Best score first, as RankCandidates gives them: left, right, left, right, right.
  std::vector<RankedCandidate> ranked;
  const double xs[] = {1.0, 4.0, 2.0, 5.0, 3.5};
  for (int i = 0; i < 5; ++i) {
    RankedCandidate r;
    r.candidate.start = Pose2(xs[i], 1.0, 0.0);
    r.score = 5.0 - i;
    ranked.push_back(r);
  }
  std::vector<RankedCandidate> in_right = ranked;
  PutRobotsRoomFirst(in_right, rooms, {4.5, 2.0});
  const double expected[] = {4.0, 5.0, 3.5, 1.0, 2.0};
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(in_right[size_t(i)].candidate.start.x, expected[i]) << i;
  // In the left room: its two ahead of the right room's one between them.
  std::vector<RankedCandidate> in_left = ranked;
  PutRobotsRoomFirst(in_left, rooms, {0.5, 0.5});
  const double expected_left[] = {1.0, 2.0, 4.0, 5.0, 3.5};
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(in_left[size_t(i)].candidate.start.x, expected_left[i]) << i;
  // Standing in the wall (no room's floor): the objective's order.
  std::vector<RankedCandidate> in_wall = ranked;
  PutRobotsRoomFirst(in_wall, rooms, {3.05, 0.2});
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(in_wall[size_t(i)].candidate.start.x, xs[i]) << i;
}

}  // namespace
}  // namespace meander::planner
