#pragma once
// Validators for the subcommands' counted options, whose message states the valid range in
// the option's own terms (CLI11's ranges print their unbounded end as 1.79769e+308).
#include <CLI/CLI.hpp>
#include <string>

namespace chipdem::app {

// An integer in [0, most]; `zero_means` says what 0 stands for ("all cores").
CLI::Validator countFromZero(long most, const std::string& zero_means);

}  // namespace chipdem::app
