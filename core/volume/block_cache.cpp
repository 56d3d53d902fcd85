#include "volume/block_cache.h"

#include <bit>

namespace mv {

namespace {

// splitmix64's finaliser: every input bit reaches every output bit.
uint64_t mix(uint64_t x)
{
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    x ^= x >> 31;
    return x;
}

} // namespace

void BlockKeyBuilder::add(uint64_t bits)
{
    a_ = mix(a_ ^ bits) + 0x9e3779b97f4a7c15ull;
    b_ = mix(b_ + std::rotl(bits, 29) * 0xd6e8feb86659fd93ull) ^ a_;
}

void BlockKeyBuilder::add(double value)
{
    add(std::bit_cast<uint64_t>(value));
}

void BlockKeyBuilder::add(const Ball& ball)
{
    for (int k = 0; k < 3; ++k)
        add(ball.center[k]);
    add(ball.radius);
    add(ball.density);
    for (int k = 0; k < 3; ++k)
        add(ball.axis[k]);
    if (ball.shape == Shape::Ball)
        return; // a point's or capsule's field does not depend on its rotation
    add(uint64_t(ball.shape));
    for (int k = 0; k < 3; ++k)
        add(ball.size[k]);
    for (int k = 0; k < 4; ++k)
        add(ball.rotation.coeffs()[k]);
}

bool BlockCache::find(const BlockKey& key, BlockSums& out)
{
    const std::lock_guard lock(mutex_);
    if (const auto it = current_.find(key); it != current_.end()) {
        out = it->second;
        ++hits_;
        return true;
    }
    const auto it = previous_.find(key);
    if (it == previous_.end())
        return false;
    out = it->second;
    ++hits_;
    current_.insert_or_assign(key, it->second); // still in use: it moves to the younger generation
    previous_.erase(it);
    return true;
}

void BlockCache::store(const BlockKey& key, const BlockSums& sums)
{
    const std::lock_guard lock(mutex_);
    if (current_.size() >= capacity_) {
        previous_ = std::move(current_);
        current_.clear();
    }
    current_.insert_or_assign(key, sums);
}

size_t BlockCache::size() const
{
    const std::lock_guard lock(mutex_);
    return current_.size() + previous_.size();
}

uint64_t BlockCache::hits() const
{
    const std::lock_guard lock(mutex_);
    return hits_;
}

} // namespace mv
