#pragma once
namespace chipdem {
// Process exit codes: what every command's entry point returns (app/, render/, studies/).
enum ExitCode : int {
  kExitOk = 0,
  kExitDiffers = 1,         // compare: something differs
  kExitCriteriaFailed = 1,  // validate: a validation criterion fails (the same code as a difference)
  kExitBadInput = 2,        // bad scene, option or input file
  kExitSimulationFailed = 3,// the engine stopped on a diagnostic (NaN, overlap, energy)
  kExitCasesFailed = 3,     // study: a case failed, or is missing or interrupted (collect)
  kExitIoError = 4,         // could not write outputs
  kExitInterrupted = 130,   // SIGINT/SIGTERM: outputs closed cleanly
};
}  // namespace chipdem
