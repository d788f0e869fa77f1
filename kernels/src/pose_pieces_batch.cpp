#include "simd/lanes.h"

#include <swath/pose_pieces.h>

namespace swath::line_scan {

void posesBatch(const PosePiece* pieces, const std::size_t* piece, const double* line,
                const PosesWithSlopesOut& out, std::size_t n) {
  simd::poses(pieces, piece, line, out, n);
}

void poseSlopesBatch(const PosePiece* pieces, const std::size_t* piece, const double* line,
                     const PoseSlopesOut& out, std::size_t n) {
  simd::poseSlopes(pieces, piece, line, out, n);
}

void locatePiecesBatch(const PosePieceIndex& index, const double* line, std::size_t* piece,
                       std::size_t n) {
  simd::locatePieces(index, line, piece, n);
}

}  // namespace swath::line_scan
