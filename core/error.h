#pragma once
#include <stdexcept>
#include <string>

namespace mv {

// The root of MetaVol's exceptions; main() catches it and reports.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Bad input: a scene file or an option that breaks a rule (exit code 2).
class InputError : public Error {
public:
    using Error::Error;
};

// A job refused up front because it would pass a cell, memory, work or edge budget (exit code 1: the request
// is valid, and a larger budget would run it). It is an InputError to everything but the exit code: the
// job was asked for with options that do not fit.
class BudgetRefused : public InputError {
public:
    using InputError::InputError;
};

// A job stopped on request (Ctrl+C, a window closing) before it finished: nothing was written (exit code 1).
class Interrupted : public Error {
public:
    using Error::Error;
};

// A job stopped while running because it passed its work budget (exit code 1: unlike a refusal up front,
// the request looked affordable when it started). Nothing was written.
class BudgetExhausted : public Error {
public:
    using Error::Error;
};

// An output that cannot be written (exit code 1).
class IoError : public Error {
public:
    using Error::Error;
};

} // namespace mv
