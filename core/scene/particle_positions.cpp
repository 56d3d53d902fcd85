#include "scene/particle_positions.h"

#include "scene/scene_io.h"

#include <cstring>
#include <vector>

namespace mv {

ParticlePositions::ParticlePositions(std::shared_ptr<const void> owner, const void* data, Precision precision,
                                     size_t frames, size_t balls, std::string file)
    : owner_(std::move(owner)), data_(static_cast<const unsigned char*>(data)), precision_(precision), frames_(frames),
      balls_(balls), file_(std::move(file))
{
}

double ParticlePositions::value(size_t index) const
{
    // memcpy: a .npy's data need not be aligned for its type, and a mapped file's bytes are read once each.
    if (precision_ == Precision::Float32) {
        float v;
        std::memcpy(&v, data_ + index * sizeof(float), sizeof v);
        return double(v);
    }
    double v;
    std::memcpy(&v, data_ + index * sizeof(double), sizeof v);
    return v;
}

Eigen::Vector3d ParticlePositions::center(size_t frame, size_t ball) const
{
    const size_t i = (frame * balls_ + ball) * 3;
    return {value(i), value(i + 1), value(i + 2)};
}

std::optional<std::string> ParticlePositions::firstBadValue() const
{
    const size_t count = frames_ * balls_ * 3;
    for (size_t i = 0; i < count; ++i) {
        const double v = value(i);
        if (const std::string problem = numberProblem(v, false); !problem.empty()) {
            const size_t frame = i / (balls_ * 3), ball = i / 3 % balls_;
            return "[" + std::to_string(frame) + ", " + std::to_string(ball) + ", " + std::to_string(i % 3) +
                   "]: " + problem;
        }
    }
    return std::nullopt;
}

std::shared_ptr<const ParticlePositions> ParticlePositions::withBallShifted(size_t ball,
                                                                            const Eigen::Vector3d& delta) const
{
    auto copy = std::make_shared<std::vector<double>>(frames_ * balls_ * 3);
    for (size_t i = 0; i < copy->size(); ++i)
        (*copy)[i] = value(i);
    for (size_t frame = 0; frame < frames_; ++frame)
        for (int k = 0; k < 3; ++k)
            (*copy)[(frame * balls_ + ball) * 3 + size_t(k)] += delta[k];
    const double* data = copy->data();
    return std::make_shared<const ParticlePositions>(std::move(copy), data, Precision::Float64, frames_, balls_);
}

} // namespace mv
