// The netplay layer's parts on their own: the wire format's round trips and
// refusals, the input quantisation, the link simulator's fates, the input
// delay and time sync rules, and the rollback session against a straight
// run of the same race (bots, a late car, a leaver) — no network.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "traction/level_io.hpp"
#include "traction/netplay/game.hpp"
#include "traction/netplay/link_sim.hpp"
#include "traction/netplay/rollback.hpp"
#include "traction/netplay/time_sync.hpp"
#include "traction/netplay/wire.hpp"
#include "traction/vehicle_io.hpp"

using namespace traction;
using namespace traction::netplay;

namespace {

Message roundTrip(const Message& m, int seats = 4) {
    const std::vector<std::uint8_t> b = encodeMessage(m);
    Message out;
    std::string why;
    EXPECT_TRUE(decodeMessage(b.data(), b.size(), seats, out, why)) << why;
    return out;
}

std::string refusal(const std::vector<std::uint8_t>& b, int seats = 4) {
    Message out;
    std::string why;
    EXPECT_FALSE(decodeMessage(b.data(), b.size(), seats, out, why));
    return why;
}

Inputs sampleInputs() {
    Inputs in;
    in.frame = 1234;
    in.advantage = -9;
    in.clock_ms = 777;
    in.echo_ms = 555;
    in.echo_age_ms = 12;
    in.events_total = 2;
    in.hash_ack = 1200;
    in.acks = {{0, 1230}, {2, 1229}};
    in.blocks = {{1, 1225, {WireInput{255, 0, -127, 10, 1}, WireInput{3, 4, 5, 6, 2}}}};
    in.first_hash = 1190;
    in.hashes = {0x1122334455667788ull, 42};
    return in;
}

MatchDef cityMatch(int players, int bots) {
    static const auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    static const auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    static const auto course = computeCourse(*level, *buggy);
    MatchDef m;
    m.level = level;
    m.vehicle = buggy;
    m.course = course;
    m.players = players;
    m.bots = bots;
    return m;
}

/// Player p's input at frame f: a wavy drive, different for each.
WireInput scripted(int p, std::uint32_t f) {
    DriverInput in;
    in.throttle = 0.6 + 0.4 * std::sin(0.01 * f + p);
    in.steer = 0.5 * std::sin(0.03 * f + 2 * p);
    return quantize(in);
}

}  // namespace

TEST(NetplayWire, EveryKindRoundTrips) {
    Message m;
    m.token = 0xdeadbeefcafef00dull;
    m.payload = sampleInputs();
    const Message back = roundTrip(m);
    EXPECT_EQ(back.token, m.token);
    const Inputs& in = std::get<Inputs>(back.payload);
    EXPECT_EQ(in.frame, 1234u);
    EXPECT_EQ(in.advantage, -9);
    EXPECT_EQ(in.hash_ack, 1200u);
    ASSERT_EQ(in.blocks.size(), 1u);
    EXPECT_EQ(in.blocks[0].inputs[0], (WireInput{255, 0, -127, 10, 1}));
    EXPECT_EQ(in.hashes[0], 0x1122334455667788ull);

    m.payload = Welcome{2, 4, 3, 5, 1800, "city", "buggy", 11, 13, true};
    const Welcome w = std::get<Welcome>(roundTrip(m).payload);
    EXPECT_EQ(w.level, "city");
    EXPECT_EQ(w.vehicle_hash, 13u);
    EXPECT_TRUE(w.running);

    SeatEvent e{3, 600, SeatEvent::Type::AddPlayer, 2, -12.5, 40.25, 1.5};
    m.payload = e;
    const SeatEvent eb = std::get<SeatEvent>(roundTrip(m).payload);
    EXPECT_EQ(eb.frame, 600u);
    EXPECT_DOUBLE_EQ(eb.y, 40.25);

    m.payload = State{598, 99, 604, 6, 16, {SeatEvent{0, 606, SeatEvent::Type::AddPlayer, 1, 1, 2, 3}}, {1, 2, 3, 4}};
    const State sb = std::get<State>(roundTrip(m).payload);
    EXPECT_EQ(sb.bytes, (std::vector<std::uint8_t>{1, 2, 3, 4}));
    EXPECT_EQ(sb.events.size(), 1u);
}

TEST(NetplayWire, RefusesWhatIsNotAMessage) {
    Message m;
    m.token = 5;
    m.payload = sampleInputs();
    std::vector<std::uint8_t> b = encodeMessage(m);
    EXPECT_EQ(refusal({1, 2, 3}), "a message: shorter than the 14-byte header");
    std::vector<std::uint8_t> bad = b;
    bad[0] ^= 1;
    EXPECT_EQ(refusal(bad), "a message: not a netplay message (no TNP2 magic)");
    bad = b;
    bad[4] = 9;
    EXPECT_EQ(refusal(bad), "a message: protocol version 9, this build speaks 1");
    bad = b;
    bad.push_back(0);
    EXPECT_EQ(refusal(bad), "Inputs: 1 bytes after the end");
    bad = b;
    bad.resize(b.size() - 3);
    EXPECT_NE(refusal(bad).find("Inputs: too short"), std::string::npos);
    // A seat beyond the match's.
    EXPECT_EQ(refusal(b, 2), "Inputs: an ack's seat 2 is beyond the match's 2 seats");
    // More inputs in a block than the limit.
    Inputs many = sampleInputs();
    many.blocks[0].inputs.assign(33, WireInput{});
    m.payload = many;
    EXPECT_EQ(refusal(encodeMessage(m)), "Inputs: 33 inputs in a block, at most 32");
    // A flag bit no input has.
    Inputs flags = sampleInputs();
    flags.blocks[0].inputs[0].flags = 8;
    m.payload = flags;
    EXPECT_EQ(refusal(encodeMessage(m)), "Inputs: an input's flags have unknown bits");
    // A pose that is not finite.
    m.payload = SeatEvent{0, 1, SeatEvent::Type::AddBot, 0, std::nan(""), 0, 0};
    EXPECT_EQ(refusal(encodeMessage(m)), "Event: an event's x is not finite");
    // A name that is not printable.
    m.payload = Hello{kProtocolVersion, 1, false, false, 0, std::string("a\0b", 3)};
    EXPECT_EQ(refusal(encodeMessage(m)), "Hello: the name has a byte that is not printable ASCII");
    // Too large for anything but a State.
    std::vector<std::uint8_t> huge = encodeMessage(Message{1, Leave{}});
    huge.resize(kMaxMessageBytes + 1);
    EXPECT_EQ(refusal(huge), "a message: Leave of 8193 bytes, at most 8192");
}

TEST(NetplayWire, QuantisesAsTheWorldClamps) {
    DriverInput in;
    in.throttle = 2.0;
    in.brake = std::nan("");
    in.steer = -3.0;
    in.handbrake = 0.5;
    in.reverse = true;
    in.shift = -1;
    const WireInput w = quantize(in);
    EXPECT_EQ(w.throttle, 255);
    EXPECT_EQ(w.brake, 0);
    EXPECT_EQ(w.steer, -127);
    EXPECT_EQ(w.handbrake, 128);
    EXPECT_EQ(w.flags, 1 | 4);
    const DriverInput back = expand(w);
    EXPECT_DOUBLE_EQ(back.steer, -1.0);
    EXPECT_EQ(back.shift, -1);
    EXPECT_EQ(quantize(back), w);
}

TEST(NetplayLink, FatesAreSeededAndWithinTheirBounds) {
    LinkConfig c;
    c.delay_ms = 80;
    c.jitter_ms = 20;
    c.loss = 0.05;
    c.duplicate = 0.01;
    c.seed = 3;
    LinkFates a(c, 0), b(c, 0), other(c, 1);
    int lost = 0, differ = 0;
    for (int i = 0; i < 20000; ++i) {
        const LinkFates::Fate fa = a.next(), fb = b.next(), fo = other.next();
        EXPECT_EQ(fa.lost, fb.lost);
        EXPECT_EQ(fa.delay_ms, fb.delay_ms);
        differ += fa.delay_ms != fo.delay_ms;
        lost += fa.lost;
        EXPECT_GE(fa.delay_ms, 60.0);
        EXPECT_LE(fa.delay_ms, 100.0);
    }
    EXPECT_NEAR(lost / 20000.0, 0.05, 0.006);
    EXPECT_GT(differ, 19000);
    c.jitter_ms = 90;
    EXPECT_THROW(LinkFates(c, 0), std::invalid_argument);
}

TEST(NetplayTime, InputDelayIsTheOneWayTimeInFrames) {
    const double frame = 1000.0 / 60.0;
    EXPECT_EQ(inputDelayFor(0.0, frame, 8), 0u);
    EXPECT_EQ(inputDelayFor(100.0, frame, 8), 3u);   // 50 ms one way: 3 frames
    EXPECT_EQ(inputDelayFor(250.0, frame, 8), 8u);   // 125 ms: 7.5 frames, so 8
    EXPECT_EQ(inputDelayFor(110.0, frame, 8), 4u);   // 55 ms: 3.3
    EXPECT_EQ(inputDelayFor(600.0, frame, 8), 8u);   // at most
}

TEST(NetplayTime, AdvantageAndTheFollowersAdjustment) {
    TimeSync behind;
    // I am at 100; the host said 110 half a 100 ms round trip ago (3 frames).
    behind.heard(110, 0.0, 100.0, 100, 1000.0 / 60.0);
    EXPECT_NEAR(behind.localAdvantage(), -13.0, 1e-9);
    EXPECT_EQ(behind.recommendAdjust(30.0), -13.0);
    behind.acted(-13.0);
    EXPECT_EQ(behind.recommendAdjust(30.0), 0.0);
    TimeSync ahead;
    ahead.heard(100, 0.0, 0.0, 140, 1000.0 / 60.0);
    EXPECT_EQ(ahead.recommendAdjust(30.0), 30.0);  // at most
    RttMeter rtt;
    for (double ms : {100.0, 102.0, 98.0, 900.0, 101.0}) rtt.sample(ms);
    EXPECT_EQ(rtt.medianMs(), 101.0);  // a slow turn's 900 ms does not move it
}

// The session with late and wrong predictions ends where a straight run with
// every input known ends: bots (whose drivers are saved and restored with the
// World) and seat events included.
TEST(NetplayRollback, EndsAtTheStraightRunsHash) {
    const MatchDef match = cityMatch(3, 1);
    const std::vector<bool> starting{true, true, false};  // seat 3 joins late
    SeatEvent join{0, 200, SeatEvent::Type::AddPlayer, 2, 0, 0, 0};
    SeatEvent leave{1, 300, SeatEvent::Type::ToBot, 1, 0, 0, 0};
    const std::uint32_t n = 420;

    RaceGame straight(match, starting, 4);
    {
        RaceGame probe(match, starting, 4);
        const Pose p = probe.placeFor(2);
        join.x = p.position.x;
        join.y = p.position.y;
        join.heading = p.heading_rad;
    }
    for (std::uint32_t f = 0; f < n; ++f) {
        FrameInput in;
        in.seats = {scripted(0, f), f < 300 ? scripted(1, f) : WireInput{}, f >= 200 ? scripted(2, f) : WireInput{}, WireInput{}};
        if (f == 200) in.events.push_back(join);
        if (f == 300) in.events.push_back(leave);
        straight.step(in);
    }

    RaceGame game(match, starting, 20);
    RollbackSession s(game, 4, 16, 20);
    std::uint32_t given1 = 0, given2 = 200;
    for (std::uint32_t f = 0; f < n; ++f) {
        s.addInput(0, f, scripted(0, f));
        // Seat 2's inputs come 7 frames late, seat 3's in bursts of 10.
        for (; given1 + 7 <= f && given1 < 300; ++given1) s.addInput(1, given1, scripted(1, given1));
        if (f % 10 == 0) {
            for (; given2 < f && given2 < n; ++given2) s.addInput(2, given2, scripted(2, given2));
        }
        if (f == 195) {
            ASSERT_EQ(s.addEvent(join), RollbackSession::Take::Taken);
        }
        if (f == 305) {
            ASSERT_EQ(s.addEvent(leave), RollbackSession::Take::Taken);  // after its frame: a rollback
        }
        s.rollbackIfNeeded();
        ASSERT_TRUE(s.canAdvance()) << "frame " << f;
        s.advance();
    }
    for (; given1 < 300; ++given1) s.addInput(1, given1, scripted(1, given1));
    for (; given2 < n; ++given2) s.addInput(2, given2, scripted(2, given2));
    s.rollbackIfNeeded();
    EXPECT_GT(s.stats().rollbacks, 10u);
    EXPECT_GE(s.stats().max_depth, 7u);
    EXPECT_GE(s.confirmed(), n);
    EXPECT_EQ(s.finalFrames(), n);
    EXPECT_EQ(game.hash(), straight.hash());
    EXPECT_EQ(game.seats()[1].kind, SeatKind::Bot);
    EXPECT_EQ(game.seats()[2].kind, SeatKind::Player);
    EXPECT_NE(game.seats()[2].car, 0u);
}

TEST(NetplayRollback, RefusesInputsItCannotTake) {
    const MatchDef match = cityMatch(2, 0);
    RaceGame game(match, {true, true}, 20);
    RollbackSession s(game, 2, 16, 20);
    EXPECT_EQ(s.addInput(5, 0, WireInput{}), RollbackSession::Take::Refused);  // no such seat
    EXPECT_EQ(s.addInput(1, kInputWindow + 10, WireInput{}), RollbackSession::Take::Refused);  // beyond the window
    EXPECT_EQ(s.addInput(1, 0, WireInput{}), RollbackSession::Take::Taken);
    EXPECT_EQ(s.addInput(1, 0, WireInput{1, 0, 0, 0, 0}), RollbackSession::Take::Duplicate);  // the first one stands
    EXPECT_EQ(s.input(1, 0), WireInput{});
    // At the barrier with no remote inputs.
    for (int f = 0; f < 40 && s.canAdvance(); ++f) {
        s.addInput(0, s.frame(), WireInput{});
        s.advance();
    }
    EXPECT_EQ(s.frame(), 1u + 16u);  // frame 0 confirmed, 16 predicted beyond it
    EXPECT_FALSE(s.canAdvance());
}

TEST(NetplayGame, StateBytesRestoreToTheSameHash) {
    const MatchDef match = cityMatch(2, 0);
    RaceGame a(match, {true, true}, 4);
    for (std::uint32_t f = 0; f < 120; ++f) {
        FrameInput in;
        in.seats = {scripted(0, f), scripted(1, f)};
        a.step(in);
    }
    RaceGame b(match, 4);
    b.restoreBytes(a.saveBytes());
    EXPECT_EQ(b.hash(), a.hash());
    EXPECT_EQ(b.tick(), 120u);
    std::vector<std::uint8_t> bytes = a.saveBytes();
    bytes[5] = 3;  // another seat count
    EXPECT_THROW(b.restoreBytes(bytes), std::invalid_argument);
    bytes.resize(10);
    EXPECT_THROW(b.restoreBytes(bytes), std::invalid_argument);
    EXPECT_EQ(b.hash(), a.hash());  // unchanged by the refusals
}

// A late joiner's start: the bytes of a race with bots restore into an
// empty race of the match and both go on to the same hash (the drivers
// come with the World, issue 31's DriverSet in the extension).
TEST(NetplayGame, BotsComeWithTheStateBytes) {
    const MatchDef match = cityMatch(2, 2);
    RaceGame a(match, {true, true}, 4);
    auto play = [](RaceGame& g, std::uint32_t from, std::uint32_t to) {
        for (std::uint32_t f = from; f < to; ++f) {
            FrameInput in;
            in.seats = {scripted(0, f), scripted(1, f), WireInput{}, WireInput{}};
            if (f == 150) in.events.push_back(SeatEvent{0, 150, SeatEvent::Type::ToBot, 1, 0, 0, 0});
            g.step(in);
        }
    };
    play(a, 0, 240);
    RaceGame b(match, 4);
    b.restoreBytes(a.saveBytes());
    EXPECT_EQ(b.hash(), a.hash());
    EXPECT_EQ(b.seats()[1].kind, SeatKind::Bot);
    play(a, 240, 480);
    play(b, 240, 480);
    EXPECT_EQ(b.hash(), a.hash());
    // The World's own bytes (no race in them) are refused by name.
    RaceGame c(match, 4);
    const std::vector<std::uint8_t> world_only = a.world().saveStateBytes();
    try {
        c.restoreBytes(world_only);
        ADD_FAILURE() << "restored";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "netplay game state: the World's bytes carry no race (no TNPG extension)");
    }
}

TEST(NetplayGame, TheIdentitiesOfWhatPeersMustShare) {
    const MatchDef match = cityMatch(2, 0);
    EXPECT_EQ(contentHash(*match.level), contentHash(loadLevel("city")));
    EXPECT_NE(contentHash(*match.level), contentHash(loadLevel("snow")));
    EXPECT_NE(contentHash(*match.vehicle), contentHash(loadVehicle("buggy_v8")));
    EXPECT_EQ(determinismIdentity(), determinismIdentity());
    EXPECT_NE(determinismIdentity(), 0u);
}
