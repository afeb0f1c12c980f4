// Example config:
//   - id: homography
//     type: geom.FeatureHomography
//     in: {reference: reference.image, image: source.image}
//     params: {features: akaze, estimator: magsac}
//
// The homography from a reference image (a once-per-run io.ImageFile) onto each query image, from
// local features: for textured objects and planar scenes.
#include "feature_homography.hpp"
#include "stages.hpp"

namespace vp::geom {

namespace {

class FeatureHomographyStage final : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Homography from the reference image onto the image, from local features matched with the ratio test and a "
        "robust estimator, refined on the inliers. Fails the item when too few matches agree.");
    c.input<Image>("reference", "The reference (8-bit, grey or colour): usually a once-per-run io.ImageFile");
    c.input<Image>("image", "The query (8-bit, grey or colour)");
    c.output<Homography>("homography", "H from reference pixels onto image pixels, matches, inliers, method");
    c.choice("features", &FeatureSettings::features, Features::akaze,
             {{"akaze", Features::akaze}, {"orb", Features::orb}, {"sift", Features::sift}},
             "Local features: akaze, orb or sift");
    c.choice("estimator", &FeatureSettings::estimator, Estimator::magsac,
             {{"magsac", Estimator::magsac}, {"ransac", Estimator::ransac}},
             "Robust estimator: magsac (OpenCV's USAC_MAGSAC) or ransac");
    c.param("max_features", &FeatureSettings::max_features, 4000, "Features kept per image (orb, sift)")
        .range(10, 1000000);
    c.param("ratio", &FeatureSettings::ratio, 0.8, "Ratio test: nearest over second-nearest distance, at most")
        .range(0.1, 1.0);
    c.param("reprojection", &FeatureSettings::reprojection, 3.0, "Inlier threshold, pixels").range(0.1, 100.0);
    c.param("min_inliers", &FeatureSettings::min_inliers, 12, "Fewer inliers fail the item").range(4, 100000);
  }

  void open(const Params& p) override { s_ = p.settings<FeatureSettings>(); }

  void process(Context& ctx) override {
    const cv::Mat& reference = ctx.in<Image>("reference").pixels;
    // A once-per-run reference is the same for every item: its features are found once per
    // instance. Holding its pixels keeps their address from being reused by another image.
    if (reference.data != reference_.data || reference.size() != reference_.size()) {
      reference_features_ = detect_features(reference, s_);
      reference_ = reference;
    }
    const ImageFeatures query = detect_features(ctx.in<Image>("image").pixels, s_);
    ctx.out("homography", feature_homography(reference_features_, query, s_));
  }

 private:
  FeatureSettings s_;
  cv::Mat reference_;
  ImageFeatures reference_features_;
};

}  // namespace

void register_feature_homography(Registrar& r) { r.stage<FeatureHomographyStage>("geom.FeatureHomography"); }

}  // namespace vp::geom
