#pragma once
// What kernel thinning (kernel_thinning.cpp) shares with the kernel matrix (kernel_matrix.cpp).

#include <cstddef>

namespace cmcl::localization::kernel_rows {

// acc[y] += row[y], y < n.
void accumulate(double* acc, const double* row, std::size_t n);

}  // namespace cmcl::localization::kernel_rows
