// vtr calibrate: stereo calibration from image pairs of a chessboard or ChArUco
// board; writes a rig file (rectified rig + raw calibration) and a PNG page.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "file_roles.hpp"
#include "option_checks.hpp"
#include "output_paths.hpp"
#include "vtr/calibration/calibrate_folder.hpp"
#include "vtr/calibration/calibration_error.hpp"
#include "vtr/calibration/calibration_page.hpp"
#include "vtr/calibration/calibration_summary.hpp"
#include "vtr/io/rig_file.hpp"

namespace vtr::cli {
namespace {

struct CalibrateOptions {
  std::string images, board = "9x6", out, page, pattern = "chessboard";
  std::string dictionary = "DICT_4X4_50";
  double square = 0.0, marker = 0.0, alpha = 0.0;
  int distortion = 5;
  bool side_by_side = false;
};

calibration::BoardConfig boardConfig(const CalibrateOptions& opt) {
  calibration::BoardConfig board;
  board.type = calibration::parseBoardType(opt.pattern);
  std::tie(board.cols, board.rows) = calibration::parseBoardSize(opt.board);
  board.square = opt.square;
  board.marker = opt.marker;
  board.dictionary = opt.dictionary;
  if (auto err = calibration::validationError(board)) throw std::invalid_argument(*err);
  return board;
}

std::string pagePath(const CalibrateOptions& opt) {
  return opt.page.empty() ? std::filesystem::path(opt.out).replace_extension(".png").string()
                          : opt.page;
}

void createFolderOf(const std::filesystem::path& file) {
  if (!file.parent_path().empty()) std::filesystem::create_directories(file.parent_path());
}

void calibrate(const CalibrateOptions& opt) {
  const calibration::BoardConfig board = boardConfig(opt);
  const std::string page = pagePath(opt);
  requireWritable(opt.out, "--out", true);  // before minutes of work, not after
  requireWritable(page, opt.page.empty() ? "the page (--out with .png)" : "--page", true);
  FileRoles()
      .inputFolderOpenForOutputs("--images", opt.images)
      .output("--out", opt.out)
      .output(opt.page.empty() ? "the page (--out with .png)" : "--page", page)
      .check();
  calibration::CalibrationConfig config;
  config.distortion_coefficients = opt.distortion;
  config.alpha = opt.alpha;
  const calibration::CalibrationRun run =
      calibration::calibrateFolder(opt.images, board, opt.side_by_side, config);
  std::cout << calibration::formatCalibration(run, board);
  io::RigFile rig_file;
  rig_file.rig = run.calibration.rectified.rig;
  rig_file.raw = run.calibration.rectified.raw;
  if (opt.side_by_side) rig_file.frames = io::FrameLayout::kSideBySide;
  createFolderOf(opt.out);
  io::writeRigFile(opt.out, rig_file);
  createFolderOf(page);
  calibration::writeCalibrationPage(page, run, board);
  std::cout << "wrote " << opt.out << " and " << page << "\n";
}

}  // namespace

void addCalibrateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "calibrate", "Stereo calibration from image pairs of a board: writes a rig file");
  auto opt = std::make_shared<CalibrateOptions>();
  cmd->add_option("--images", opt->images,
                  "Folder of pairs: left*/right* files, left/ and right/ folders, or "
                  "side-by-side images")
      ->required();
  cmd->add_option("--board", opt->board,
                  "COLSxROWS: inner corners of a chessboard (9x6), squares of a ChArUco board")
      ->required();
  cmd->add_option("--square", opt->square, "Side of a board square, metres")->required();
  cmd->add_option("--out", opt->out, "Rig file to write (rig.yaml)")->required();
  cmd->add_option("--page", opt->page, "PNG page to write (default: --out with .png)");
  cmd->add_option("--pattern", opt->pattern, "chessboard or charuco")->capture_default_str();
  cmd->add_option("--marker", opt->marker, "ChArUco: side of a marker, metres");
  cmd->add_option("--dictionary", opt->dictionary, "ChArUco: ArUco dictionary")
      ->capture_default_str();
  cmd->add_flag("--side-by-side", opt->side_by_side,
                "Each image holds left | right (and the rig file says frames: side-by-side)");
  cmd->add_option("--distortion", opt->distortion,
                  "Distortion coefficients: 5 (k1 k2 p1 p2 k3) or 4 (k3 = 0)")
      ->check(CLI::IsMember({4, 5}))
      ->capture_default_str();
  cmd->add_option("--alpha", opt->alpha,
                  "Rectification: 0 keeps only valid pixels, 1 keeps every raw pixel")
      ->check(numberIn(0.0, 1.0))
      ->capture_default_str();
  cmd->callback([opt] {
    try {
      calibrate(*opt);
    } catch (const cv::Exception& e) {  // one the steps did not name a file for
      throw calibration::openCvError("calibrate --images " + opt->images, e);
    }
  });
}

}  // namespace vtr::cli
