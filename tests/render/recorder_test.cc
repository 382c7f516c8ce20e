// The rollout recorder: frame timing in simulated time, PNG frames, trails.
#include <gtest/gtest.h>

#include <cairo.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/config.h"
#include "render/recorder.h"
#include "test_util.h"

namespace swarmnav::render {
namespace {

namespace fs = std::filesystem;

TEST(Recorder, OneFramePerPeriodOfSimulatedTime) {
  auto m = testing::LoadTestModel("red_box.xml");
  m->opt.timestep = 0.01;
  testing::DataPtr d(mj_makeData(m.get()));
  const fs::path dir = testing::FreshDir("frames");
  RecorderOptions o;
  o.frames_dir = (dir / "frames").string();
  o.fps = 10;
  o.render.width = 64;
  o.render.height = 48;
  auto rec = Recorder::Create(m.get(), o, {{"box", true, {-1.0, 0.0}, 0.2}});
  mj_forward(m.get(), d.get());
  rec->Observe(d.get());
  for (int i = 0; i < 100; ++i) {
    mj_step(m.get(), d.get());
    rec->Observe(d.get());
  }
  rec->Finish();
  // 1 s at 10 fps, frames at t = 0, 0.1, …, 1.0 → 11 frames.
  EXPECT_EQ(rec->frames(), 11);
  int files = 0;
  for (const auto& e : fs::directory_iterator(o.frames_dir)) {
    ++files;
    EXPECT_EQ(e.path().extension(), ".png");
  }
  EXPECT_EQ(files, 11);
  cairo_surface_t* s = cairo_image_surface_create_from_png((fs::path(o.frames_dir) / "frame_000010.png").c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(s), 64);
  EXPECT_EQ(cairo_image_surface_get_height(s), 48);
  cairo_surface_destroy(s);
}

// Renderers taking turns on their threads give the frames (and the video) one renderer gives, also
// with a tracking camera, whose view eases towards the body frame by frame.
TEST(Recorder, RenderThreadsGiveTheSameFramesAndVideo) {
  auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  for (const std::string camera : {"top", "track:box"}) {
    std::vector<std::string> want;
    std::string want_video;
    for (int threads : {1, 2, 3}) {
      auto m = testing::LoadTestModel("red_box.xml");
      m->opt.timestep = 0.01;
      testing::DataPtr d(mj_makeData(m.get()));
      d->qvel[0] = 1.5;  // the box slides off sideways while it falls
      const fs::path dir = testing::FreshDir("threads" + std::to_string(threads));
      RecorderOptions o;
      o.frames_dir = (dir / "frames").string();
      o.video_path = (dir / "v.mp4").string();
      o.fps = 30;
      o.render.width = 96;
      o.render.height = 64;
      o.render.camera = ParseCameraSpec(camera);
      o.render_threads = threads;
      auto rec = Recorder::Create(m.get(), o, {{"box", true, {-1.0, 0.0}, 0.2}});
      mj_forward(m.get(), d.get());
      rec->Observe(d.get());
      for (int i = 0; i < 40; ++i) {
        mj_step(m.get(), d.get());
        rec->Observe(d.get());
      }
      rec->Finish();
      ASSERT_EQ(rec->frames(), 13);  // t = 0 .. 0.4 s at 30 fps
      std::vector<std::string> got;
      for (int k = 0; k < rec->frames(); ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%06d.png", k);
        got.push_back(bytes(fs::path(o.frames_dir) / name));
      }
      if (threads == 1) {
        want = got;
        want_video = bytes(o.video_path);
        EXPECT_NE(want.front(), want.back()) << camera;  // the view changes over the run
        continue;
      }
      for (size_t k = 0; k < got.size(); ++k) EXPECT_EQ(got[k], want[k]) << camera << ", frame " << k << ", " << threads << " threads";
      EXPECT_EQ(bytes(o.video_path), want_video) << camera << ", " << threads << " threads";
    }
  }
  RecorderOptions bad;
  bad.frames_dir = (testing::FreshDir("bad_threads") / "f").string();
  bad.render_threads = 0;
  auto m = testing::LoadTestModel("red_box.xml");
  EXPECT_THROW(Recorder::Create(m.get(), bad, {}), InputError);
}

TEST(Recorder, RefusesUnknownAgentsAndMissingOutputs) {
  auto m = testing::LoadTestModel("red_box.xml");
  RecorderOptions o;
  EXPECT_THROW(Recorder::Create(m.get(), o, {}), InputError);  // neither video nor frames
  o.frames_dir = (testing::FreshDir("refuse") / "f").string();
  EXPECT_THROW(Recorder::Create(m.get(), o, {{"car7", false, {}, 0.2}}), InputError);
  o.fps = -1;
  EXPECT_THROW(Recorder::Create(m.get(), o, {}), InputError);
}

TEST(Recorder, ParsesFrameSizes) {
  int w = 0, h = 0;
  ParseFrameSize("640x480", "--size", &w, &h);
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 480);
  EXPECT_THROW(ParseFrameSize("640", "--size", &w, &h), InputError);
  EXPECT_THROW(ParseFrameSize("640x480x3", "--size", &w, &h), InputError);
  EXPECT_THROW(ParseFrameSize("-1x5", "--size", &w, &h), InputError);
}

}  // namespace
}  // namespace swarmnav::render
