// SPDX-License-Identifier: MIT
#include "learning/episode_pool.h"

#include "sim/params/server_params.h"

namespace rc2d::learn {

namespace ph = rc2d::physics;

TrainingModels trainingModels(bool noisy) {
    TrainingModels m;
    m.world = ph::Model::withDefaultType(params::ServerParams::v19Defaults());
    m.plan = m.world.noiseFree();
    if (!noisy) m.world = m.plan;
    return m;
}

const TrainingModels& TrainingModelCache::get(bool noisy) {
    auto& m = noisy ? noisy_ : plain_;
    if (!m) m = trainingModels(noisy);
    return *m;
}

TrainingEpisode runEpisodeJob(const TrainingModels& m, const CollectSpec& spec,
                              const valuefn::ValueFunction& v, const EpisodeJob& job) {
    ph::Rng rng(ph::Rng::seedFor(spec.seed ^ 0xE915ULL, job.index));
    const auto start = skills::simStateOf(job.start, m.world);
    return spec.teacher
               ? runTeacherEpisode(m.world, m.plan, start, spec.actions, spec.epsilon, rng, spec.max_cycles)
               : runTrainingEpisode(m.world, m.plan, start, v, spec.actions, spec.epsilon, rng, spec.max_cycles);
}

std::vector<TrainingEpisode> ThreadEpisodePool::run(const CollectSpec& spec, const valuefn::ValueFunction& v,
                                                    const std::vector<EpisodeJob>& jobs,
                                                    const std::function<bool()>& stop) {
    const TrainingModels& models = models_.get(spec.noisy);
    std::vector<TrainingEpisode> out(jobs.size());
    parallelFor(jobs.size(), threads_, [&](std::size_t i) {
        if (!stop || !stop()) out[i] = runEpisodeJob(models, spec, v, jobs[i]);
    });
    return out;
}

}  // namespace rc2d::learn
