#pragma once
#include <algorithm>
#include <cstddef>
#include <memory>

namespace mv {

// A stack of plain values that grows without zero-filling: the subdivision pushes and pops the kept balls of
// each level millions of times, and std::vector::resize would clear every slot it adds.
template <typename T>
class PodStack {
public:
    size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    T* data() { return data_.get(); }
    const T* data() const { return data_.get(); }
    T& operator[](size_t i) { return data_[i]; }
    const T& operator[](size_t i) const { return data_[i]; }
    void resize(size_t n)
    {
        reserve(n);
        size_ = n;
    }
    void push_back(const T& v) // NOLINT(readability-identifier-naming): std::vector's name
    {
        reserve(size_ + 1);
        data_[size_++] = v;
    }
    void reserve(size_t n)
    {
        if (n <= capacity_)
            return;
        const size_t grown = std::max(n, 2 * capacity_ + 16);
        std::unique_ptr<T[]> bigger(new T[grown]);
        std::copy(data_.get(), data_.get() + size_, bigger.get());
        data_ = std::move(bigger);
        capacity_ = grown;
    }

private:
    std::unique_ptr<T[]> data_;
    size_t size_ = 0;
    size_t capacity_ = 0;
};

} // namespace mv
