#include "studies/atomic_text_file.h"

#include <filesystem>
#include <fstream>

#include "engine/io/hdf5_handles.h"

namespace chipdem::studies {

void writeTextFileAtomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw h5::IoError("cannot write '" + path + "'");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw h5::IoError("cannot write '" + path + "': " + ec.message());
}

}  // namespace chipdem::studies
