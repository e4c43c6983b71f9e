// The command line's shared reading (tools/traction/cli_args.*): "--opt=value"
// for every option of every command alike, a flag given a value refused, and
// the option names a usage text gives "did you mean".
#include <gtest/gtest.h>

#include "cli_args.hpp"

namespace traction::cli {
namespace {

// Reads args as a command's loop does: --laps takes a value, --quiet none.
std::vector<std::string> walk(const Args& args) {
    std::vector<std::string> seen;
    ArgCursor arg(args);
    while (arg.next()) {
        if (arg.current() == "--laps") seen.push_back("laps=" + arg.value());
        else if (arg.current() == "--quiet") seen.push_back("quiet");
        else seen.push_back(arg.current());
    }
    return seen;
}

TEST(ArgCursor, AnOptionsValueMayFollowAnEqualsSign) {
    EXPECT_EQ(walk({"city", "--laps=2", "--quiet"}), (std::vector<std::string>{"city", "laps=2", "quiet"}));
    EXPECT_EQ(walk({"--laps", "2"}), (std::vector<std::string>{"laps=2"}));
    EXPECT_EQ(walk({"--laps="}), (std::vector<std::string>{"laps="})) << "an empty value is a value";
    EXPECT_EQ(walk({"--laps=a=b"}), (std::vector<std::string>{"laps=a=b"})) << "the first '=' splits";
    EXPECT_EQ(walk({"-x=1", "a=b"}), (std::vector<std::string>{"-x=1", "a=b"})) << "only --options split";
}

TEST(ArgCursor, AFlagGivenAValueIsRefused) {
    try {
        walk({"--quiet=yes", "city"});
        ADD_FAILURE() << "no error";
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "--quiet takes no value, got \"--quiet=yes\"");
    }
    EXPECT_THROW(walk({"city", "--quiet=1"}), UsageError) << "the last argument too";
    EXPECT_THROW(walk({"--laps"}), UsageError) << "a value missing";
}

TEST(UsageOptions, AreTheOptionsAUsageTextNames) {
    const std::string usage =
        "usage: traction x LEVEL [--strict] [--quiet]\n"
        "  --laps N     laps (default 3; --laps 0: free)\n"
        "  --camera follow|look-ahead  the camera\n"
        "  see traction--help for more\n";
    EXPECT_EQ(usageOptions(usage), (std::vector<std::string>{"--strict", "--quiet", "--laps", "--camera"}));
}

TEST(HasOption, FindsAnOptionAloneOrWithItsValue) {
    EXPECT_TRUE(hasOption({"city", "--video", "x.mp4"}, "--video"));
    EXPECT_TRUE(hasOption({"city", "--video=x.mp4"}, "--video"));
    EXPECT_FALSE(hasOption({"city", "--videos"}, "--video"));
    EXPECT_FALSE(hasOption({"--cars", "4"}, "--car"));
}

}  // namespace
}  // namespace traction::cli
