// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "learning/episode.h"
#include "learning/train_episode.h"
#include "valuefn/byte_io.h"

namespace rc2d::learn {

// A small binary codec for what episode collection sends between processes (learning/
// mpi_pool.h): every field, bit for bit, so a state decoded on another process gives the same
// computation as the original (skills::sameState). Host byte order: the processes of one run
// run the same binary. Readers set ByteReader's failure flag on truncated input.

void putSimState(valuefn::ByteWriter& w, const skills::SimState& s);
skills::SimState getSimState(valuefn::ByteReader& r);

void putSituation(valuefn::ByteWriter& w, const Situation& s);
Situation getSituation(valuefn::ByteReader& r);

void putEpisode(valuefn::ByteWriter& w, const TrainingEpisode& e);
TrainingEpisode getEpisode(valuefn::ByteReader& r);

void putActionConfig(valuefn::ByteWriter& w, const skills::LearntActionConfig& a);
skills::LearntActionConfig getActionConfig(valuefn::ByteReader& r);

}  // namespace rc2d::learn
