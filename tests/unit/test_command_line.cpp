// The commands' one parser (app/cli/command_line.hpp): what it reads, what it refuses and how,
// and the --help it generates from a command's option table.
#include "app/cli/command_line.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "app/config/json_fields.hpp"

namespace handover::app {
namespace {

using ::testing::HasSubstr;

const CommandSpec& exampleCommand() {
  static const CommandSpec spec{
      QStringLiteral("--example"),
      {QStringLiteral("--example --input FILE [--count N] [--set key=value ...]"),
       QStringLiteral("    [--fast]")},
      QStringLiteral("An example command whose summary is long enough to be wrapped over more "
                     "than one line of the help text, between words."),
      {{QStringLiteral("example"), QString(), QStringLiteral("select the command")},
       {QStringLiteral("input"), QStringLiteral("FILE"), QStringLiteral("the file read")},
       {QStringLiteral("count"), QStringLiteral("N"), QStringLiteral("how many")},
       {QStringLiteral("gain"), QStringLiteral("G"), QStringLiteral("a gain")},
       {QStringLiteral("set"), QStringLiteral("key=value"),
        QStringLiteral("a parameter; repeatable, applied in the order given, which matters when "
                       "the same key is set twice on one command line")},
       {QStringLiteral("a-very-long-option-name"), QStringLiteral("VALUE"),
        QStringLiteral("its description starts on the next line")},
       {QStringLiteral("fast"), QString(), QStringLiteral("a flag")}},
      1,
      QStringLiteral("exit status: 0 ran\n")};
  return spec;
}

std::string usageErrorOf(const QStringList& arguments) {
  try {
    parseCommand(exampleCommand(), arguments);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "(accepted)";
}

TEST(CommandLine, ReadsValuesFlagsRepeatsAndOnePositional) {
  const ParsedCommand command =
      parseCommand(exampleCommand(), {"--example", "--input", "a.json", "--set", "x=1", "--fast",
                                      "--set", "x=2", "--count=7", "rest.csv"});
  EXPECT_TRUE(command.isSet(QStringLiteral("example")));
  EXPECT_TRUE(command.isSet(QStringLiteral("fast")));
  EXPECT_EQ(command.text(QStringLiteral("input")), QStringLiteral("a.json"));
  EXPECT_EQ(command.texts(QStringLiteral("set")), (QStringList{"x=1", "x=2"}));
  EXPECT_EQ(command.integer(QStringLiteral("count"), 1, 1, 10), 7);
  EXPECT_EQ(command.positionals(), QStringList{"rest.csv"});
  // Options not given read as their fallbacks.
  EXPECT_EQ(command.text(QStringLiteral("gain"), QStringLiteral("none")), QStringLiteral("none"));
  EXPECT_DOUBLE_EQ(command.number(QStringLiteral("gain"), 2.5, 0.0, 10.0), 2.5);
}

TEST(CommandLine, RefusesWhatTheCommandDoesNotTakeNamingIt) {
  EXPECT_EQ(usageErrorOf({"--example", "--frobnicate"}),
            "unknown argument \"--frobnicate\" for --example; try --example --help");
  EXPECT_EQ(usageErrorOf({"--example", "-x"}),
            "unknown argument \"-x\" for --example; try --example --help");
  EXPECT_EQ(usageErrorOf({"--example", "one.csv", "two.csv"}),
            "unknown argument \"two.csv\" for --example; try --example --help");
  EXPECT_EQ(usageErrorOf({"--example", "--input"}), "--input: a value is missing");
  EXPECT_EQ(usageErrorOf({"--example", "--input", ""}), "--input: a value is missing");
}

TEST(CommandLine, AValueOutOfItsRangeNamesTheOptionTheValueAndTheRange) {
  const ParsedCommand command = parseCommand(exampleCommand(), {"--count", "0", "--gain", "1e400"});
  try {
    command.integer(QStringLiteral("count"), 1, 1, 10);
    FAIL() << "0 accepted";
  } catch (const ConfigError& error) {
    EXPECT_STREQ(error.what(), "--count: \"0\" is not an integer in [1, 10]");
  }
  try {
    command.number(QStringLiteral("gain"), 1.0, 0.0, 10.0);
    FAIL() << "1e400 accepted";
  } catch (const ConfigError& error) {
    EXPECT_STREQ(error.what(), "--gain: \"1e400\" is not a number in [0, 10]");
  }
}

TEST(CommandLine, TheHelpListsEveryOptionWrappedWithinEightyColumns) {
  std::ostringstream help;
  printCommandHelp(exampleCommand(), help);
  const std::string text = help.str();
  EXPECT_THAT(text, HasSubstr("usage: handover-studio --example --input FILE"));
  // A synopsis line that starts with blanks continues the usage, without the program's name.
  EXPECT_THAT(text, HasSubstr("\n                       [--fast]\n"));
  for (const CommandOption& option : exampleCommand().options) {
    EXPECT_THAT(text, HasSubstr("  --" + option.name.toStdString())) << option.name.toStdString();
  }
  EXPECT_THAT(text, HasSubstr("  --help"));
  EXPECT_THAT(text, HasSubstr("  --a-very-long-option-name VALUE\n"
                              "                      its description starts on the next line"));
  EXPECT_THAT(text, HasSubstr("exit status: 0 ran\n"));
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    EXPECT_LT(QString::fromStdString(line).size(), 80) << line;
  }
}

TEST(CommandLine, HelpIsAskedByEitherSpelling) {
  EXPECT_TRUE(asksForHelp({"--example", "--help"}));
  EXPECT_TRUE(asksForHelp({"-h"}));
  EXPECT_FALSE(asksForHelp({"--example", "--helpful"}));
}

}  // namespace
}  // namespace handover::app
