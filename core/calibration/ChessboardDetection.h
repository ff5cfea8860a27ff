#pragma once

#include <opencv2/core/types.hpp>
#include <vector>

namespace cv {
class Mat;
}

namespace retrace::calibration {

struct ChessboardSettings;

/// How carefully to look for the board.
enum class BoardSearch {
  Preview,  ///< a quick look for a live view: no subpixel refinement
  Refined,  ///< corners refined to subpixel accuracy (11×11 window), for calibrating
};

/// Looks for the board's inner corners in an 8-bit grey image as OpenCV's calibration sample does
/// (adaptive threshold, normalised image, fast check); row by row, empty when not found. The
/// command line, the calibrator and the GUI wizard's live view all use it.
std::vector<cv::Point2f> findChessboard(const cv::Mat& grey, const ChessboardSettings& settings,
                                        BoardSearch search);

}  // namespace retrace::calibration
