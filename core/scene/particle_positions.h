#pragma once
#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

namespace mv {

// Every ball's centre at every frame, as a particle simulation writes them: a (frames, balls, 3) array of
// float32 or float64 in C order, read in place. The array is not copied: `owner` keeps its memory alive (a
// mapped .npy file, a NumPy array), so a scene that carries it costs O(frames x balls) once, however often it
// is copied, and a frame's centres are read straight from it.
class ParticlePositions {
public:
    enum class Precision { Float32, Float64 };

    // data: frames * balls * 3 values of the given precision, C order, any alignment; owner keeps it alive.
    // file: where the array was read from (empty for an array in memory).
    ParticlePositions(std::shared_ptr<const void> owner, const void* data, Precision precision, size_t frames,
                      size_t balls, std::string file = {});

    size_t frames() const { return frames_; }
    size_t balls() const { return balls_; }
    Precision precision() const { return precision_; }
    const std::string& file() const { return file_; }
    const void* data() const { return data_; } // frames() * balls() * 3 values of precision()

    // The centre of `ball` at `frame` (< frames(), < balls()), as a double: a float32 value converts exactly.
    Eigen::Vector3d center(size_t frame, size_t ball) const;

    // The first value that no scene could hold as a coordinate (numberProblem: finite, at most 1e100 in
    // magnitude), as "[frame, ball, axis]: reason", or nullopt when every value is fine. One pass over the array.
    std::optional<std::string> firstBadValue() const;

    // A copy in memory (float64, no file) in which `ball` is moved by delta at every frame: what an edit
    // of a ball placed by positions makes, as a track is shifted whole.
    std::shared_ptr<const ParticlePositions> withBallShifted(size_t ball, const Eigen::Vector3d& delta) const;

private:
    double value(size_t index) const;

    std::shared_ptr<const void> owner_;
    const unsigned char* data_;
    Precision precision_;
    size_t frames_, balls_;
    std::string file_;
};

} // namespace mv
