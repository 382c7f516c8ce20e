// The MPI job outside mpirun (a job of one process) and the byte encoding of results sent between
// ranks. The collectives across two ranks are tests/mpi/mpi_test.sh.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dist/bytes.h"
#include "dist/job.h"

namespace swarmnav::dist {
namespace {

TEST(DistJob, OutsideMpirunIsAJobOfOneProcess) {
  EXPECT_EQ(Rank(), 0);
  EXPECT_EQ(Size(), 1);
  EXPECT_TRUE(IsRoot());
  EXPECT_FALSE(Active());
  EXPECT_EQ(AllGather("abc"), std::vector<std::string>{"abc"});
  EXPECT_EQ(Broadcast("xyz"), "xyz");
  float f[2] = {1.5f, -2.0f};
  SumToAll(f, 2);
  EXPECT_EQ(f[0], 1.5f);
  EXPECT_EQ(f[1], -2.0f);
  EXPECT_EQ(SumToAll(7LL), 7);
  EXPECT_EQ(MinToAll(-3LL), -3);
  EXPECT_NO_THROW(RequireSame("anything", "the command line"));
}

TEST(DistBytes, ValuesComeBackBitForBit) {
  ByteWriter w;
  w.Put(0.1).Put(std::numeric_limits<double>::infinity()).Put(42).Put(std::string("robot")).Put(true);
  ByteReader r(w.bytes());
  EXPECT_EQ(r.Get<double>(), 0.1);
  EXPECT_TRUE(std::isinf(r.Get<double>()));
  EXPECT_EQ(r.Get<int>(), 42);
  EXPECT_EQ(r.GetString(), "robot");
  EXPECT_TRUE(r.Get<bool>());
  EXPECT_TRUE(r.done());
}

TEST(DistBytes, ATruncatedMessageIsAnError) {
  ByteWriter w;
  w.Put(std::string("a long name"));
  const std::string cut = w.bytes().substr(0, w.bytes().size() - 3);
  ByteReader r(cut);
  EXPECT_THROW(r.GetString(), std::runtime_error);
}

}  // namespace
}  // namespace swarmnav::dist
