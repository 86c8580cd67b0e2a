#include "environments/grid.h"

#include <gtest/gtest.h>

#include <set>

#include "core/rng.h"
#include "tests/core/scripted_rng.h"

namespace rlbridge {
namespace {

void Configure(Grid& grid, const char* name, const char* value) {
  grid.Parameters().Resolve(name, "grid").SetText(value);
  grid.ParametersChanged();
}

Action<int> Move(int a) { return Action<int>{a}; }

TEST(GridTest, DescribesTheSimpleMap) {
  Grid grid;
  EXPECT_EQ(grid.Width(), 8);
  EXPECT_EQ(grid.Height(), 11);
  auto description = grid.Description();
  EXPECT_EQ(description.state.dimensions[0].min, 0);
  EXPECT_EQ(description.state.dimensions[0].max, 87);
  EXPECT_EQ(description.action.Count(0, "test"), 4);
  EXPECT_EQ(description.discount, 0.95);
}

TEST(GridTest, CichoszMapsHaveTheirSizesAndFixedStarts) {
  Grid grid;
  Configure(grid, "grid_type", "cichosz-ttd-rbtd");
  EXPECT_EQ(grid.Width() * grid.Height(), 400);
  grid.StartEpisode();
  EXPECT_EQ(grid.CurrentState().SingleValue(), 18 * 20 + 1);
  Configure(grid, "grid_type", "cichosz-phd");
  EXPECT_EQ(grid.Width() * grid.Height(), 100);
  grid.StartEpisode();
  EXPECT_EQ(grid.CurrentState().SingleValue(), 6 * 10 + 2);
}

TEST(GridTest, WallsAndEdgesCostAStepAndLeaveThePositionAlone) {
  Grid grid;
  grid.PlaceAt(0, 0);
  EXPECT_EQ(grid.PerformAction(Move(3)), -1);  // y-1: off the top
  EXPECT_EQ(grid.PerformAction(Move(2)), -1);  // x-1: off the left
  EXPECT_EQ(grid.CurrentState().SingleValue(), 0);
  grid.PlaceAt(1, 0);
  EXPECT_EQ(grid.PerformAction(Move(1)), -1);  // (1,1) is a wall
  EXPECT_EQ(grid.CurrentState().SingleValue(), 1);
  EXPECT_EQ(grid.PerformAction(Move(0)), -1);  // free: moves
  EXPECT_EQ(grid.CurrentState().SingleValue(), 2);
}

TEST(GridTest, EnteringTheGoalPaysZeroAndIsTerminal) {
  Grid grid;
  grid.PlaceAt(2, 2);  // the goal (2,3) is right below
  EXPECT_EQ(grid.PerformAction(Move(1)), 0);
  EXPECT_TRUE(grid.CurrentState().IsTerminal());
  EXPECT_EQ(grid.CurrentState().SingleValue(), 3 * 8 + 2);
}

TEST(GridTest, RejectsAnActionOutsideItsRange) {
  Grid grid;
  EXPECT_THROW(grid.PerformAction(Move(4)), std::runtime_error);
}

std::set<int> StartCells(Grid& grid, Rng& rng, int draws) {
  grid.BindRng(rng);
  std::set<int> cells;
  for (int i = 0; i < draws; ++i) {
    grid.StartEpisode();
    EXPECT_FALSE(grid.CurrentState().IsTerminal());
    cells.insert(grid.CurrentState().SingleValue());
  }
  return cells;
}

TEST(GridTest, UniformStartReachesEveryFreeCellIncludingTheLastRowAndColumn) {
  Grid grid;
  SeededRng rng(1, "environment");
  std::set<int> cells = StartCells(grid, rng, 5000);
  int free_cells = 0;
  for (int y = 0; y < grid.Height(); ++y)
    for (int x = 0; x < grid.Width(); ++x) free_cells += grid.CellAt(x, y) == Grid::kFree;
  EXPECT_EQ(static_cast<int>(cells.size()), free_cells);
  EXPECT_TRUE(cells.count(10 * 8 + 7));  // bottom-right corner
}

TEST(GridTest, DotRLStartNeverUsesTheLastRowOrColumn) {
  Grid grid;
  Configure(grid, "start_draw", "dotrl");
  SeededRng rng(1, "environment");
  std::set<int> cells = StartCells(grid, rng, 5000);
  EXPECT_EQ(cells.size(), 38u);  // COMPONENTS.md §4.7: 38 possible random starts
  for (int cell : cells) {
    EXPECT_NE(cell % 8, 7);
    EXPECT_NE(cell / 8, 10);
  }
}

// golden_traces.txt, "Grid Simple SeqRandom start, actions 0,1,2,3 cycling".
TEST(GridTest, DotRLStartAndMovesMatchTheGoldenTrace) {
  Grid grid;
  Configure(grid, "start_draw", "dotrl");
  testing::GoldenRatioRng rng;
  grid.BindRng(rng);
  grid.StartEpisode();
  EXPECT_EQ(grid.CurrentState().SingleValue(), 20);
  std::vector<int> states;
  for (int t = 0; t < 8; ++t) {
    EXPECT_EQ(grid.PerformAction(Move(t % 4)), -1);
    states.push_back(grid.CurrentState().SingleValue());
  }
  EXPECT_EQ(states, (std::vector<int>{21, 21, 20, 20, 21, 21, 20, 20}));
}

TEST(GridTest, CloneHasTheSameMapAndItsOwnPosition) {
  Grid grid;
  Configure(grid, "grid_type", "cichosz-phd");
  grid.PlaceAt(0, 0);
  auto copy = grid.Clone();
  copy->StartEpisode();
  EXPECT_EQ(copy->CurrentState().SingleValue(), 62);
  EXPECT_EQ(grid.CurrentState().SingleValue(), 0);
}

}  // namespace
}  // namespace rlbridge
