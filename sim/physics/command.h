// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <variant>

namespace rc2d::physics {

/// Body commands, as value objects in the server's units (power units, degrees relative to the
/// body). Clamping and discretisation happen in the physics model, exactly as the server does,
/// so a command may carry any value a client could send.
struct NoCommand {
    bool operator==(const NoCommand&) const = default;
};
struct Dash {
    double power = 0.0;
    double dir_deg = 0.0;  ///< relative to the body; (dash P) == (dash P 0)
    bool operator==(const Dash&) const = default;
};
/// The v19 bipedal dash (dash (l P D) (r P D)); either leg may be absent.
struct BipedalDash {
    std::optional<Dash> left;
    std::optional<Dash> right;
    bool operator==(const BipedalDash&) const = default;
};
struct Turn {
    double moment_deg = 0.0;
    bool operator==(const Turn&) const = default;
};
struct Kick {
    double power = 0.0;
    double dir_deg = 0.0;
    bool operator==(const Kick&) const = default;
};
struct Tackle {
    double dir_deg = 0.0;
    bool foul = false;
    bool operator==(const Tackle&) const = default;
};
struct Catch {
    double dir_deg = 0.0;
    bool operator==(const Catch&) const = default;
};
/// (move X Y) in the own-side frame (the right team's move is mirrored by the server).
struct Move {
    double x = 0.0;
    double y = 0.0;
    bool operator==(const Move&) const = default;
};

/// (turn_neck M), M in degrees relative to the current neck; its own slot, not a body command.
struct TurnNeck {
    double moment_deg = 0.0;
    bool operator==(const TurnNeck&) const = default;
};

using BodyCommand = std::variant<NoCommand, Dash, BipedalDash, Turn, Kick, Tackle, Catch, Move>;

/// Everything one player sends in one cycle that the physics model acts on.
struct PlayerCommands {
    BodyCommand body = NoCommand{};
    std::optional<double> turn_neck_deg;  ///< (turn_neck M), its own slot
    /// A bipedal dash sent AFTER the body command: it only checks the leg slots, which kick
    /// and catch do not use, so (kick ..)(dash (l ..) (r ..)) does both (fact sheet Q1). It
    /// is dropped after a dash, turn, tackle or applied move (those fill the legs), except
    /// when a tackle freeze blocked that body command. A bipedal dash sent first is `body`.
    std::optional<BipedalDash> legs = std::nullopt;
};

}  // namespace rc2d::physics
