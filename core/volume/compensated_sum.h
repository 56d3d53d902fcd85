#pragma once
#include <cmath>

namespace mv {

// Neumaier's compensated sum: the error stays near 2 eps of the total however many terms, which the
// certified bounds' final widening relies on.
class CompensatedSum {
public:
    void add(double x)
    {
        const double t = sum_ + x;
        compensation_ += std::fabs(sum_) >= std::fabs(x) ? (sum_ - t) + x : (x - t) + sum_;
        sum_ = t;
    }
    void add(const CompensatedSum& other)
    {
        add(other.sum_);
        add(other.compensation_);
    }
    double value() const { return sum_ + compensation_; }

private:
    double sum_ = 0;
    double compensation_ = 0;
};

} // namespace mv
