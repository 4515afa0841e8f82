// The run figure: drawn from a run directory's files, written whole, and clear about
// what is missing.

#include "render_test_support.hpp"
#include "run_data.hpp"

#include <formsim/render/plot.hpp>
#include <formsim/render/synthetic_scene.hpp>

#include <fstream>

namespace formsim::render {
namespace {

TEST(PlotTest, DrawsTheFigureOfASyntheticRun) {
  ::unsetenv("DISPLAY");
  testing::ScratchDir scratch;
  SyntheticSceneOptions options;
  options.duration = 40.0;
  std::string error;
  ASSERT_TRUE(writeSyntheticRun(scratch / "run", options, 0.1, error)) << error;
  PlotSettings settings;
  settings.width = 800;
  settings.height = 600;
  const auto out = scratch / "figures" / "run.png";
  ASSERT_TRUE(plotRun(scratch / "run", out, error, settings)) << error;
  Image image;
  ASSERT_TRUE(readPng(out, image, error)) << error;
  EXPECT_EQ(image.width, 800);
  EXPECT_EQ(image.height, 600);
  // Something was drawn in each quadrant (panels), and the figure is mostly white paper.
  for (auto [x0, y0] :
       {std::pair{0, 60}, std::pair{400, 60}, std::pair{0, 330}, std::pair{400, 330}}) {
    int drawn = 0;
    for (int y = y0; y < y0 + 260; ++y) {
      for (int x = x0; x < x0 + 400; ++x) {
        drawn += image.pixel(x, y)[0] < 200;
      }
    }
    EXPECT_GT(drawn, 500) << "quadrant at " << x0 << "," << y0;
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(out.parent_path()), {}), 1)
      << "no partial file left";
}

TEST(PlotTest, ReadsColumnsByNameAndFaultsFromTheSummary) {
  testing::ScratchDir scratch;
  std::ofstream(scratch / "timeseries.csv") << "extra,robot,t,y,x,heading,formation_error_m\n"
                                               "a,7,0.0,1,2,0,0.01\n"
                                               "a,9,0.0,1,3,0,0.01\n"
                                               "a,7,0.5,1.1,2,0,0.02\n";
  std::ofstream(scratch / "summary.json")
      << R"({"scenario": "two", "faults": [{"kind": "delay", "t_start": 0.2}]})";
  RunData run;
  std::string error;
  ASSERT_TRUE(loadRun(scratch.path(), 0.15, run, error)) << error;
  EXPECT_EQ(run.scenario, "two");
  ASSERT_EQ(run.robots.size(), 2u);
  EXPECT_EQ(run.robots[0].id, "7");
  EXPECT_EQ(run.robots[0].t.size(), 2u);
  // x, y are the hand point; without axle_x, axle_y the axle is 0.15 m behind it.
  EXPECT_DOUBLE_EQ(run.robots[0].handX[0], 2.0);
  EXPECT_DOUBLE_EQ(run.robots[0].x[0], 1.85);
  EXPECT_EQ(run.formationError.size(), 2u);
  ASSERT_EQ(run.faults.size(), 1u);
  EXPECT_LT(run.faults[0].tEnd, 0.0);
  EXPECT_FALSE(run.hasEstimationM);
}

TEST(PlotTest, MissingFilesAndColumnsAreNamed) {
  testing::ScratchDir scratch;
  std::string error;
  EXPECT_FALSE(plotRun(scratch / "nothing", scratch / "out.png", error));
  EXPECT_NE(error.find("timeseries.csv"), std::string::npos) << error;
  std::ofstream(scratch / "timeseries.csv") << "t,robot,x\n0,1,0\n";
  RunData run;
  EXPECT_FALSE(loadRun(scratch.path(), 0.15, run, error));
  EXPECT_NE(error.find("lacks the column(s) y"), std::string::npos) << error;
  EXPECT_FALSE(std::filesystem::exists(scratch / "out.png"));
}

}  // namespace
}  // namespace formsim::render
