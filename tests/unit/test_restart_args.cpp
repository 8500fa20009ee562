// The arguments that head a fix's restart record (restart_args.h): equal
// definitions match, each kind of argument names what differs.

#include "restart_args.h"

#include <gtest/gtest.h>

#include <cfloat>

using namespace granwave;

namespace {
RestartArgs drive(int group, int dim, double amplitude, double freq, const std::string &id)
{
  return RestartArgs()
      .choice("group", group, {"all", "left", "right"})
      .choice("dimension", dim, {"x", "y", "z"})
      .number("amplitude", amplitude)
      .number("frequency", freq)
      .text("accel", id);
}
}    // namespace

TEST(RestartArgs, EqualDefinitionsMatch)
{
  const auto head = drive(1, 0, 1.2e-5, 100, "f_integ").encode();
  EXPECT_EQ(head.size(), 7u);
  EXPECT_EQ(drive(1, 0, 1.2e-5, 100, "f_integ").mismatch(head.data()), "");
}

TEST(RestartArgs, NamesTheFirstDifferingArgument)
{
  const auto head = drive(1, 0, 1.2e-5, 100, "f_integ").encode();
  EXPECT_EQ(drive(0, 1, 1.2e-5, 100, "f_integ").mismatch(head.data()),
            "group: restart file left, this command all");
  EXPECT_EQ(drive(1, 1, 1.2e-5, 100, "f_integ").mismatch(head.data()),
            "dimension: restart file x, this command y");
  EXPECT_EQ(drive(1, 0, 1.2e-5, 200, "f_integ").mismatch(head.data()),
            "frequency: restart file 100, this command 200");
  // numbers appear as typed: the shortest form that reads back exactly
  EXPECT_EQ(drive(1, 0, 1.25e-5, 100, "f_integ").mismatch(head.data()),
            "amplitude: restart file 1.2e-05, this command 1.25e-05");
  EXPECT_EQ(drive(1, 0, 1.2e-5, 100, "").mismatch(head.data()),
            "accel: restart file another ID, this command (none)");
}

TEST(RestartArgs, UnknownChoiceIndexShownAsNumber)
{
  const auto head = RestartArgs().choice("group", 7, {"all"}).encode();
  EXPECT_EQ(RestartArgs().choice("group", 0, {"all"}).mismatch(head.data()),
            "group: restart file #7, this command all");
}

TEST(RestartArgs, LargestNumbersRoundTrip)
{
  const auto head = RestartArgs().number("xwindow XHI", DBL_MAX).encode();
  EXPECT_EQ(RestartArgs().number("xwindow XHI", DBL_MAX).mismatch(head.data()), "");
  EXPECT_EQ(RestartArgs().number("xwindow XHI", 0.2).mismatch(head.data()),
            "xwindow XHI: restart file 1.7976931348623157e+308, this command 0.2");
}

TEST(RestartArgs, RecordOfAnOlderVersionIsRecognised)
{
  // an untagged record starts with a clock time
  const double old_record[] = {0.0125, 3.0};
  EXPECT_NE(drive(1, 0, 1e-5, 100, "").mismatch(old_record).find("older granwave"),
            std::string::npos);
  const auto shorter = RestartArgs().number("frequency", 100).encode();
  EXPECT_EQ(drive(1, 0, 1e-5, 100, "").mismatch(shorter.data()),
            "the restart file's record has 1 arguments, this version 5");
}

TEST(RestartArgs, GroupChoicesFollowLammpsHoles)
{
  // group 1 deleted: LAMMPS keeps the indices of the others
  char all[] = "all", right[] = "right";
  char *names[] = {all, nullptr, right, nullptr};
  const auto choices = group_choices(names, 2);
  ASSERT_EQ(choices.size(), 3u);
  EXPECT_EQ(choices[0], "all");
  EXPECT_EQ(choices[1], "");
  EXPECT_EQ(choices[2], "right");
}

TEST(RestartArgs, TextHashIsExactInADouble)
{
  const double h = text_hash("f_integ");
  EXPECT_EQ(h, static_cast<double>(static_cast<uint64_t>(h)));
  EXPECT_NE(h, text_hash("f_integ2"));
  EXPECT_EQ(h, text_hash(std::string("f_") + "integ"));
}

TEST(RestartArgs, StateFollowsTheHeadOrStopsWithTheRemedy)
{
  const auto args = RestartArgs().number("frequency", 100);
  std::vector<double> record = args.encode();
  record.push_back(0.25);    // the state: a clock time
  std::string stopped;
  const double *state = restart_state(args, reinterpret_cast<const char *>(record.data()), "sums",
                                      [&](const std::string &why) { stopped = why; });
  EXPECT_EQ(stopped, "");
  EXPECT_EQ(state[0], 0.25);
  restart_state(RestartArgs().number("frequency", 200),
                reinterpret_cast<const char *>(record.data()), "sums",
                [&](const std::string &why) { stopped = why; });
  EXPECT_EQ(stopped, "frequency: restart file 100, this command 200; the restart file holds the "
                     "sums of that definition: define it as before to continue, or give the fix "
                     "another ID to start afresh");
}
