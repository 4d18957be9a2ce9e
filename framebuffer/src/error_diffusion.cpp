#include "colourconv/fb/error_diffusion.hpp"

#include <string>

#include "colourconv/name_table.hpp"

namespace colourconv::fb {

std::span<const DiffusionKernel> diffusion_kernels() noexcept {
  return kDiffusionKernels;
}

Result<DiffusionKernelId> diffusion_kernel_by_name(std::string_view name) {
  static constexpr auto kNames = [] {
    std::array<NameEntry<DiffusionKernelId>, kDiffusionKernels.size()> entries{};
    for (std::size_t i = 0; i < entries.size(); ++i)
      entries[i] = {kDiffusionKernels[i].name, static_cast<DiffusionKernelId>(i)};
    return NameTable<DiffusionKernelId, kDiffusionKernels.size()>("error-diffusion kernel",
                                                                  entries);
  }();
  return kNames.parse(name);
}

}  // namespace colourconv::fb
