// Example config:
//   - id: overlay
//     type: geom.DrawHomography
//     in: {image: source.image, homography: homography.homography}
//
// The outline of the homography's source image (a reference's border) drawn through H onto the
// image it maps to: where the reference lies in the query.
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "stages.hpp"

namespace vp::geom {

namespace {

class DrawHomographyStage final : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Draws the border of the homography's source image through H onto the image (green; the source's top-left "
        "corner marked), with the method and inlier count.");
    c.input<Image>("image", "The image H maps onto (8-bit, grey or colour)");
    c.input<Homography>("homography", "The homography");
    c.output<Image>("image", "A colour copy of the image with the outline");
  }

  void process(Context& ctx) override {
    const cv::Mat& in = ctx.in<Image>("image").pixels;
    const Homography& h = ctx.in<Homography>("homography");
    if (in.empty() || in.depth() != CV_8U) throw Error("geom.DrawHomography draws on 8-bit images");
    Image out;
    if (in.channels() == 1)
      cv::cvtColor(in, out.pixels, cv::COLOR_GRAY2BGR);
    else if (in.channels() == 4)
      cv::cvtColor(in, out.pixels, cv::COLOR_BGRA2BGR);
    else
      out.pixels = in.clone();
    const double w = h.from_size.width, ht = h.from_size.height;
    // H and -H are the same map: the border is in front where w has the sign it has at the centre.
    const double sense = (h.H * cv::Vec3d(w / 2, ht / 2, 1))[2] < 0 ? -1 : 1;
    std::vector<cv::Point> outline;
    for (const cv::Point2d corner : {cv::Point2d(0, 0), cv::Point2d(w, 0), cv::Point2d(w, ht), cv::Point2d(0, ht)}) {
      const cv::Vec3d q = h.H * cv::Vec3d(corner.x, corner.y, 1);
      const cv::Point2d p(q[0] / q[2], q[1] / q[2]);
      if (!(sense * q[2] > 0) || !std::isfinite(p.x) || !std::isfinite(p.y) || std::abs(p.x) > 1e6 ||
          std::abs(p.y) > 1e6) {
        throw Error("the homography sends the source's border behind its horizon or to infinity: nothing to draw");
      }
      outline.emplace_back(cvRound(p.x), cvRound(p.y));
    }
    const cv::Scalar green(60, 220, 60);
    cv::polylines(out.pixels, outline, true, green, 2, cv::LINE_AA);
    cv::circle(out.pixels, outline.front(), 5, green, -1, cv::LINE_AA);
    const std::string label = h.method + ", " + std::to_string(h.inliers) + " inliers";
    cv::putText(out.pixels, label, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, green, 1, cv::LINE_AA);
    ctx.out("image", std::move(out));
  }
};

}  // namespace

void register_draw_homography(Registrar& r) { r.stage<DrawHomographyStage>("geom.DrawHomography"); }

}  // namespace vp::geom
