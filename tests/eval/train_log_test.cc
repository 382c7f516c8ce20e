// train.csv's row, header and progress line come from one column list (eval/train_log.h).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

#include "eval/output_schema.h"
#include "eval/train_log.h"

namespace swarmnav {
namespace {

EpochStats Sample() {
  EpochStats e;
  e.stage = 1;
  e.stage_name = "stage2";
  e.epoch = 4;
  e.stage_epochs = 700;
  e.total_epochs = 105;
  e.env_steps = 1234567;
  e.wall_s = 61.5;
  e.mean_reward = -0.0123456;
  e.episode_return = std::nan("");
  e.episodes = 7;
  e.train_success = 0.25;
  e.arrive_frac = 0.5;
  e.collide_frac = 0.125;
  e.pg_loss = -0.00123;
  e.v_loss = 0.75;
  e.entropy = 1.5;
  e.approx_kl = 0.00042;
  e.clip_frac = 0.0625;
  e.explained_var = 0.333;
  e.rollout_s = 2.25;
  e.update_s = 0.96;
  return e;
}

TEST(TrainLog, RowFollowsTheHeaderWithTheStreamsFormat) {
  std::ostringstream row;
  WriteTrainCsvRow(row, Sample());
  // Integers as integers, doubles with the stream's default 6 significant digits, NaN as "nan", no
  // evaluation (eval_success < 0) as "nan".
  EXPECT_EQ(row.str(),
            "1,stage2,4,105,1234567,61.5,-0.0123456,nan,7,0.25,0.5,0.125,-0.00123,0.75,1.5,0.00042,0.0625,0.333,2.25,0.96,nan\n");
  EpochStats evaluated = Sample();
  evaluated.eval_success = 0.875;
  std::ostringstream row2;
  WriteTrainCsvRow(row2, evaluated);
  EXPECT_EQ(row2.str().substr(row2.str().rfind(',')), ",0.875\n");
  EXPECT_EQ(CsvHeader("swarmnav.train.csv"),
            "stage,stage_name,epoch,total_epochs,env_steps,wall_s,mean_reward,episode_return,episodes,train_success,"
            "arrive_frac,collide_frac,pg_loss,v_loss,entropy,approx_kl,clip_frac,explained_var,rollout_s,update_s,"
            "eval_success\n");
}

TEST(TrainLog, ProgressLine) {
  std::ostringstream line;
  WriteTrainProgress(line, Sample());
  EXPECT_EQ(line.str(),
            "[stage2    5/700]    62s steps 1.23M rew -0.012 ret   +nan ep   7 succ 0.25 arr 0.50 col 0.12 | "
            "pg -0.0012 v 0.750 kl 0.0004 ev 0.33 | 2.2s+1.0s");
  EpochStats evaluated = Sample();
  evaluated.eval_success = 0.875;
  std::ostringstream line2;
  WriteTrainProgress(line2, evaluated);
  EXPECT_EQ(line2.str().substr(line.str().size()), " | eval success 0.875");
}

TEST(TrainLog, SchemaIsTheColumnList) {
  const OutputSchema& s = FindOutputSchema("swarmnav.train.csv");
  ASSERT_EQ(s.fields.size(), TrainColumns().size());
  std::set<int> places;
  for (size_t k = 0; k < s.fields.size(); ++k) {
    EXPECT_EQ(s.fields[k].path, TrainColumns()[k].name);
    EXPECT_EQ(s.fields[k].doc, TrainColumns()[k].doc);
    if (TrainColumns()[k].progress) {
      EXPECT_TRUE(places.insert(TrainColumns()[k].progress_place).second);
    }
  }
  EXPECT_EQ(places.size(), 15u);  // each shown column has its own place
  // A file written by the writer passes `swarmnav schemas --check`.
  std::ostringstream file;
  file << CsvSchemaLine("swarmnav.train.csv") << CsvHeader("swarmnav.train.csv");
  WriteTrainCsvRow(file, Sample());
  EXPECT_TRUE(CheckOutputFile(file.str(), "train.csv").empty());
}

}  // namespace
}  // namespace swarmnav
