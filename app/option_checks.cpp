#include "app/option_checks.h"

namespace chipdem::app {

CLI::Validator countFromZero(long most, const std::string& zero_means) {
  const std::string range = "an integer from 0 (" + zero_means + ") to " + std::to_string(most);
  return CLI::Validator(
      [most, range](std::string& text) -> std::string {
        std::size_t used = 0;
        long value = -1;
        try {
          value = std::stol(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != text.size() || value < 0 || value > most) return "'" + text + "' is not valid: " + range;
        return {};
      },
      range);
}

}  // namespace chipdem::app
