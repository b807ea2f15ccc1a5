#include "bag_options.hpp"

#include <stdexcept>
#include <vector>

#include "option_checks.hpp"
#ifdef VTR_WITH_ROSBAG
#include "bag/bag_dataset.hpp"
#endif

namespace vtr::cli {

#ifdef VTR_WITH_ROSBAG
namespace {

/// The options that need `dataset`, made to need it or `bag` (checked by checkAfterParse).
std::vector<CLI::Option*> widenNeeds(CLI::App& cmd, CLI::Option* dataset) {
  std::vector<CLI::Option*> dependents;
  for (CLI::Option* o : cmd.get_options())
    if (o->get_needs().count(dataset) && o->remove_needs(dataset)) dependents.push_back(o);
  return dependents;
}

/// What CLI11 cannot say itself once --bag stands beside --dataset.
void checkAfterParse(const BagFlags& f, const CLI::Option* bag, const CLI::Option* dataset,
                     bool dataset_required, const std::vector<CLI::Option*>& dependents) {
  if (bag->count() > 0 && (f.left.empty() || f.right.empty()))
    throw CLI::RequiresError("--bag", "--left TOPIC and --right TOPIC");
  if (!dataset || dataset->count() > 0 || bag->count() > 0) return;
  const std::string either = dataset->get_name() + " or " + bag->get_name();
  if (dataset_required) throw CLI::RequiredError(either);
  for (const CLI::Option* o : dependents)
    if (o->count() > 0) throw CLI::RequiresError(o->get_name(), either);
}

}  // namespace

void addBagOptions(CLI::App& cmd, BagFlags& f, CLI::Option* dataset, CLI::Option* sim,
                   bool teach_bag) {
  auto* bag =
      cmd.add_option("--bag", f.bag, "ROS 1 bag with the stereo recording (--left, --right)");
  if (dataset) bag->excludes(dataset);
  if (sim) bag->excludes(sim);
  cmd.add_option("--left", f.left, "Bag: left image topic (sensor_msgs/Image)")->needs(bag);
  cmd.add_option("--right", f.right, "Bag: right image topic (sensor_msgs/Image)")->needs(bag);
  cmd.add_option("--left-info", f.left_info,
                 "Bag: left camera_info topic (default: camera_info beside --left)")
      ->needs(bag);
  cmd.add_option("--right-info", f.right_info,
                 "Bag: right camera_info topic (default: camera_info beside --right)")
      ->needs(bag);
  cmd.add_option("--rig", f.rig, "Bag: rig file to use instead of the camera_info topics")
      ->needs(bag);
  cmd.add_option("--truth", f.truth,
                 "Bag: ground truth, the vehicle's pose (nav_msgs/Odometry or "
                 "geometry_msgs/PoseStamped of base_link in a fixed world frame)")
      ->needs(bag);
  cmd.add_option("--sync-tolerance", f.sync_tolerance,
                 "Bag: largest left/right stamp difference of a stereo pair, s")
      ->check(numberIn(1e-9, 10.0))
      ->capture_default_str()
      ->needs(bag);
  if (teach_bag) {
    auto* teach = cmd.add_option("--teach-bag", f.teach_bag,
                                 "Bag: the bag the map was taught from (same topics), for its "
                                 "ground truth (default: --bag)")
                      ->needs(bag);
    if (CLI::Option* teach_dataset = cmd.get_option_no_throw("--teach-dataset"))
      teach->excludes(teach_dataset);
  }
  const bool required = dataset && dataset->get_required();
  if (dataset) dataset->required(false);
  const std::vector<CLI::Option*> dependents =
      dataset ? widenNeeds(cmd, dataset) : std::vector<CLI::Option*>{};
  cmd.parse_complete_callback([&f, bag, dataset, required, dependents] {
    checkAfterParse(f, bag, dataset, required, dependents);
  });
}

std::string recordingChoices() { return "--dataset DIR, --bag FILE"; }

std::shared_ptr<const io::StereoDataset> openBag(const BagFlags& f, const std::string& file) {
  rosbag_io::BagDatasetOptions o;
  o.file = file;
  o.left = f.left;
  o.right = f.right;
  o.left_info = f.left_info;
  o.right_info = f.right_info;
  o.truth = f.truth;
  o.rig = f.rig;
  o.sync_tolerance = f.sync_tolerance;
  return rosbag_io::openBagDataset(o);
}

#else

void addBagOptions(CLI::App&, BagFlags&, CLI::Option*, CLI::Option*, bool) {}

std::string recordingChoices() { return "--dataset DIR"; }

std::shared_ptr<const io::StereoDataset> openBag(const BagFlags&, const std::string& file) {
  throw std::logic_error(file + ": this vtr was built without rosbag input");
}

#endif

}  // namespace vtr::cli
