#pragma once
// The Kinect v1 sensor model's options (harness/synth/kinect_model.hpp applies them): each effect a
// documented option, on by default, with its source. Plain data and its spelling by name, so that an
// experiment file can describe a synthetic sequence without the renderer.
#include <string>
#include <vector>

namespace rgbd::synth {

struct KinectSetting {
  // --- Depth ---------------------------------------------------------------------------------------
  /// Disparity quantised to 1/8 px (Khoshelham & Oude Elberink, "Accuracy and resolution of Kinect depth
  /// data", Sensors 2012, sec. 2.3 and eq. 10: depth z = f b / d, so a disparity step of 1/8 px is a depth
  /// step of z^2 / (8 f b), growing with z^2). f is the IR camera's focal length (px), b the
  /// projector-camera baseline: the disparity is measured in the IR image, not in the registered colour one.
  bool quantise = true;
  double baseline_m = 0.075;   ///< Khoshelham & Oude Elberink 2012, sec. 2.1: ~7.5 cm
  double ir_focal_px = 580.0;  ///< IR camera focal length (ROS kinect_calibration technical description: ~580 px)
  double subpixel = 8.0;       ///< disparity steps per pixel
  /// Axial noise of depth_noise.hpp (Nguyen et al. 2012, eq. 6), drawn in disparity so it composes with the
  /// quantisation as on the sensor: sigma_d = sigma_z f b / z^2, with the quantisation's own share taken out
  /// of sigma_z (pre_quantisation_sigma below), since Nguyen et al. measured the quantised output.
  bool axial_noise = true;
  /// Lateral noise: each depth pixel sees the surface hit by a ray from a point off the pixel centre by
  /// N(0, sigma) px, at that surface's depth along the pixel's own ray (Nguyen et al. 2012, sec. 4.2:
  /// sigma_L ~ 0.8 px for angles below 60 deg, measured at edges). So the jitter moves depth edges; inside
  /// a surface the axial noise alone scatters the depth, as Nguyen et al. find it flat over 10-60 deg.
  double lateral_px = 0.8;
  /// Projector shadow: no depth where the projector, 7.5 cm to the camera's +x (Kinect v1: projector on the
  /// sensor's right as it looks forward, IR camera on its left), cannot see the surface the camera sees,
  /// so a band without depth lies beside every foreground edge on the side away from the projector.
  bool projector_shadow = true;
  /// Grazing incidence: no depth with probability rising linearly from 0 at `grazing_start_deg` to 1 at
  /// `grazing_end_deg` between the ray and the surface normal (Nguyen et al. 2012, fig. 7: the error
  /// grows sharply past ~70 deg and the data thins out toward 90 deg).
  double grazing_start_deg = 70.0, grazing_end_deg = 85.0;
  /// Materials: a low-IR-albedo surface (Material::ir_dark) returns no depth with `dark_dropout`
  /// probability; a specular one (Material::specular) with `specular_dropout`, and always within
  /// `highlight_deg` of the mirror direction, where the pattern saturates the IR camera.
  double dark_dropout = 0.85, specular_dropout = 0.6, highlight_deg = 12.0;
  /// Depth edges: the sensor's block matching (correlation windows of ~9 px) can fail on a window that
  /// straddles a depth discontinuity; pixels within `edge_px` of a jump larger than `edge_jump` x depth
  /// return no depth with `edge_dropout` probability. Off by default: on fr1/xyz's tune half (frames
  /// 0-119 against synthetic seed 1, `rgbd-bench realism`) 6.4% of the pixels near depth edges lack depth,
  /// and the shadow alone already gives the synthetic desk 16% (0.2: 21%, 0.5: 28%).
  double edge_px = 2.0, edge_jump = 0.05, edge_dropout = 0.0;
  /// Foreground fattening: a correlation window that straddles a depth edge matches the nearer surface's
  /// pattern, so the foreground's depth spreads up to about half a window past its edge, over the farther
  /// surface and into the projector's shadow (window-based stereo's "foreground fattening", Scharstein &
  /// Szeliski 2002, IJCV 47, sec. 5). A pixel takes the nearest depth returned within `fattening_px` when
  /// that is nearer by more than `edge_jump` x its own depth, or when the shadow left it without depth
  /// (so a shadow also closes from its far side, where the window sees the farther surface's pattern).
  /// 0 = off. 4 px (half the sensor's ~9 px window), chosen on fr1/xyz's tune half (frames 0-119 against
  /// synthetic seed 1, experiments/tuning/kinect_fattening.yaml, `rgbd-bench realism`) from 0, 2 and 4:
  /// missing depth within 5 px of an edge 14.7 / 11.0 / 9.4% against the real 6.4%; colour gradient on
  /// depth edges (peak over ring) 2.32 / 1.87 / 1.46 against the real 1.16. The rank correlations
  /// (success 0.41 / 0.32 / 0.48, ATE 0.20 / 0.25 / 0.38; intervals ~ +-0.5) did not separate them.
  double fattening_px = 4.0;
  double min_depth = 0.5, max_depth = 6.0;  ///< m: Kinect v1 operating range; outside it, no depth
  /// Registration border: TUM's depth is registered to the colour image, whose field of view the depth
  /// camera does not wholly cover; the uncovered border has no depth. Measured on fr1/xyz's tune half
  /// (frames 0-119, every 6th): rows 0-33, the last 2 rows, the first 2 and the last 40 columns are
  /// empty in >= 92% of frames.
  double border_top_px = 34, border_bottom_px = 2, border_left_px = 2, border_right_px = 40;
  // Effects of the depth path, each off by default (so every sequence generated before them is
  // unchanged) and chosen on fr1/xyz's tune half only (experiments/tuning/kinect_depth_effects.yaml).
  /// The IR camera's viewpoint: depth is measured by the IR camera, this far along the colour camera's -x
  /// (Kinect v1: the colour camera sits between the IR camera and the projector, ~2.5 cm from the IR
  /// camera), with its own undistorted pinhole, and registered to the colour image by the driver
  /// (depth_effects.hpp): depth's occlusions and holes are then the IR camera's, not the colour
  /// camera's. 0 = depth rendered at the colour camera (the model before these effects). The projector sits
  /// baseline_m beside the IR camera either way.
  double ir_offset_m = 0.0;
  /// The registration's own error: depth lands this many colour pixels off where it belongs (on fr1/xyz
  /// the colour gradient on depth edges peaks with colour moved ~4 px from depth, `rgbd-bench realism`).
  /// Applied only with the registration, which needs the IR camera (ir_offset_m > 0; a config error otherwise).
  double registration_dx_px = 0.0, registration_dy_px = 0.0;
  /// The IR camera's rolling shutter: row v of the depth image is exposed depth_readout_s x (v / height -
  /// 1/2) after the depth stamp, as the colour camera's `rolling_shutter` does for colour.
  bool depth_rolling_shutter = false;
  double depth_readout_s = 0.030;
  /// Systematic depth distortion (depth_effects.hpp): depth x (1 + depth_scale_error + depth_radial_error
  /// (x^2 + y^2)), (x, y) the IR camera's normalised image point (~0.58 at the VGA image's corners).
  double depth_scale_error = 0.0, depth_radial_error = 0.0;
  /// Spatially correlated disparity noise: this fraction of the axial noise's variance is drawn from a
  /// field correlated over noise_correlation_px (the correlation falls to 1/e at that lag), the rest per
  /// pixel; the total sigma stays Nguyen et al.'s. The sensor's block matching (correlation windows of ~9
  /// px) shares most of each window with its neighbours, so neighbouring disparities err together.
  double correlated_noise_fraction = 0.0, noise_correlation_px = 4.0;

  // --- Colour --------------------------------------------------------------------------------------
  /// Photon transfer: a white surface under standard light at the reference exposure collects `full_well_e`
  /// electrons; the pixel value is gain x electrons / full_well (clipped), then the sRGB-like gamma, then
  /// 8 bits. Shot noise is Poisson (drawn as N(e, e), e >~ 10), read noise N(0, read_noise_e) electrons
  /// (EMVA 1288's linear camera model). full_well_e is per output pixel: the Kinect's 640 x 480 colour
  /// image comes from a 1280 x 1024 sensor, so ~4 sensor pixels of ~6000 e- each (small CMOS pixels).
  /// On fr1/xyz's tune half the flat-region noise is 0.63 grey levels; 6000 e- gives the synthetic desk
  /// 1.94, 30000 e- 0.77.
  double full_well_e = 24000.0, read_noise_e = 10.0;
  double gamma = 2.2;
  /// Optics before the sensor: a Gaussian point-spread function of this sigma (output pixels) over the
  /// linear radiance, standing for the lens blur and each pixel's area (one ray per pixel alone gives
  /// aliased, sharper-than-real edges). 0 = off.
  double optical_blur_px = 0.0;
  /// Colour filter array: each output pixel senses one colour of an RGGB Bayer mosaic (its shot and read
  /// noise drawn for that one sample) and the two others are interpolated by OpenCV's bilinear
  /// demosaicing, as the Kinect's driver does with its Bayer stream; so colour noise is spatially
  /// correlated, as on the real camera.
  /// Both are options, off by default: on fr1/xyz's tune half (experiments/tuning/kinect_desk_print.yaml,
  /// results/tuning/kinect_desk_print/tuning.md) every sigma of 0.5-1.1 px, with or without the mosaic,
  /// took the synthetic desk's keypoint counts and mean gradient further below the real ones than they
  /// already were, and the rule fixed before the sweep chose neither.
  bool bayer = false;
  /// Auto exposure (the Kinect's colour camera has one): light level L (1 = standard) gives exposure
  /// min(reference / L, max) and the remaining factor as analogue gain (<= max_gain); so low light is a
  /// longer exposure (motion blur) and then a higher gain (noise), never a colour multiplier.
  double reference_exposure_s = 0.008, max_exposure_s = 0.030, max_gain = 16.0;
  /// Motion blur: the colour image integrates over the exposure along the trajectory, sampled with one
  /// render per ~`blur_sample_px` px of image motion (at most 12).
  bool motion_blur = true;
  double blur_sample_px = 1.0;
  /// Rolling shutter (off by default: an option): row v is exposed `readout_s` x (v / height - 1/2) after
  /// the frame's stamp.
  bool rolling_shutter = false;
  double readout_s = 0.030;
  /// Lens distortion of TUM fr1's colour camera (k1 0.2624, k2 -0.9531, p1 -0.0054, p2 0.0026, k3 1.1633;
  /// TUM's file-format page), applied to colour and depth (TUM's depth is registered to colour) and
  /// written to intrinsics.txt for the methods to undo, as on real data. Off by default: an option.
  bool distortion = false;

  // --- Time ----------------------------------------------------------------------------------------
  /// Colour stamps relative to depth stamps: offset + N(0, jitter) clipped at 2.5 jitter (so every colour
  /// frame keeps a depth frame within TUM's 20 ms association). Defaults measured on fr1/xyz (rgb.txt vs
  /// depth.txt, each colour frame against its nearest depth frame: median 12.1 ms, 5-95% 7.6-16.4 ms).
  double colour_offset_s = 0.0121, colour_jitter_s = 0.0027;
  /// Of the depth stamps about i / fps (fr1/xyz: frame intervals 32.4 ms +- 2.2 ms, i.e. ~1.6 ms a stamp).
  double depth_jitter_s = 0.0016;
  /// Ground-truth clock offset: the ground-truth pose of time t is stamped t + this (off by default, for
  /// testing `rgbd-bench time-offset`, which must find it).
  double groundtruth_offset_s = 0.0;
  /// Ground truth sampled on its own clock at this rate (Hz; TUM's motion capture: 100), from 0.1 s before
  /// the first frame to 0.1 s after the last; 0 (the default): one exact pose per colour frame. A clock
  /// offset shorter than a frame period can only be measured against a sampled ground truth.
  double groundtruth_rate_hz = 0.0;
  /// Motion-capture ground-truth error (groundtruth_error.hpp), off by default: per-sample noise of the
  /// tracked pose, and one body-to-camera calibration error of these magnitudes for the whole sequence
  /// (its directions drawn from the sequence's seed). Only the written groundtruth.txt carries them; the
  /// images are rendered on the exact path.
  double groundtruth_noise_m = 0.0, groundtruth_noise_deg = 0.0;
  double calibration_error_m = 0.0, calibration_error_deg = 0.0;
};

/// A named option of KinectSetting, for the YAML key `synthetic.kinect.NAME`, the CLI flag `--kinect
/// NAME=VALUE` and the folder description (only those differing from the default).
struct KinectField {
  const char* name;
  double* number = nullptr;
  bool* flag = nullptr;
};
std::vector<KinectField> kinect_fields(KinectSetting& s);
/// Sets one option from text; ConfigError naming the accepted options on an unknown name or a bad value.
void set_kinect_option(KinectSetting& s, const std::string& name, const std::string& value);
/// ConfigError naming the option on a value outside its meaning (a negative noise, a probability above 1,
/// grazing_end_deg <= grazing_start_deg, a zero focal length, ...), so a bad config fails before rendering
/// instead of giving silently wrong images.
void validate_kinect(const KinectSetting& s);
/// "name=value ..." of the options that differ from the defaults ("" when none does).
std::string describe_kinect(const KinectSetting& s);

}  // namespace rgbd::synth
