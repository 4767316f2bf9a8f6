#include "harness/synth/config/kinect_setting.hpp"

#include <cmath>
#include <cstdio>

#include "harness/core/error.hpp"

namespace rgbd::synth {

std::vector<KinectField> kinect_fields(KinectSetting& s) {
  return {
      {"quantise", nullptr, &s.quantise},
      {"baseline_m", &s.baseline_m},
      {"subpixel", &s.subpixel},
      {"ir_focal_px", &s.ir_focal_px},
      {"axial_noise", nullptr, &s.axial_noise},
      {"lateral_px", &s.lateral_px},
      {"projector_shadow", nullptr, &s.projector_shadow},
      {"grazing_start_deg", &s.grazing_start_deg},
      {"grazing_end_deg", &s.grazing_end_deg},
      {"dark_dropout", &s.dark_dropout},
      {"specular_dropout", &s.specular_dropout},
      {"highlight_deg", &s.highlight_deg},
      {"edge_px", &s.edge_px},
      {"edge_jump", &s.edge_jump},
      {"edge_dropout", &s.edge_dropout},
      {"fattening_px", &s.fattening_px},
      {"min_depth", &s.min_depth},
      {"max_depth", &s.max_depth},
      {"border_top_px", &s.border_top_px},
      {"border_bottom_px", &s.border_bottom_px},
      {"border_left_px", &s.border_left_px},
      {"border_right_px", &s.border_right_px},
      {"ir_offset_m", &s.ir_offset_m},
      {"registration_dx_px", &s.registration_dx_px},
      {"registration_dy_px", &s.registration_dy_px},
      {"depth_rolling_shutter", nullptr, &s.depth_rolling_shutter},
      {"depth_readout_s", &s.depth_readout_s},
      {"depth_scale_error", &s.depth_scale_error},
      {"depth_radial_error", &s.depth_radial_error},
      {"correlated_noise_fraction", &s.correlated_noise_fraction},
      {"noise_correlation_px", &s.noise_correlation_px},
      {"full_well_e", &s.full_well_e},
      {"read_noise_e", &s.read_noise_e},
      {"gamma", &s.gamma},
      {"optical_blur_px", &s.optical_blur_px},
      {"bayer", nullptr, &s.bayer},
      {"reference_exposure_s", &s.reference_exposure_s},
      {"max_exposure_s", &s.max_exposure_s},
      {"max_gain", &s.max_gain},
      {"motion_blur", nullptr, &s.motion_blur},
      {"blur_sample_px", &s.blur_sample_px},
      {"rolling_shutter", nullptr, &s.rolling_shutter},
      {"readout_s", &s.readout_s},
      {"distortion", nullptr, &s.distortion},
      {"colour_offset_s", &s.colour_offset_s},
      {"colour_jitter_s", &s.colour_jitter_s},
      {"depth_jitter_s", &s.depth_jitter_s},
      {"groundtruth_offset_s", &s.groundtruth_offset_s},
      {"groundtruth_rate_hz", &s.groundtruth_rate_hz},
      {"groundtruth_noise_m", &s.groundtruth_noise_m},
      {"groundtruth_noise_deg", &s.groundtruth_noise_deg},
      {"calibration_error_m", &s.calibration_error_m},
      {"calibration_error_deg", &s.calibration_error_deg},
  };
}

void set_kinect_option(KinectSetting& s, const std::string& name, const std::string& value) {
  std::string accepted;
  for (const KinectField& f : kinect_fields(s)) {
    accepted += std::string(accepted.empty() ? "" : ", ") + f.name;
    if (name != f.name) continue;
    if (f.flag) {
      if (value == "true" || value == "1" || value == "on")
        *f.flag = true;
      else if (value == "false" || value == "0" || value == "off")
        *f.flag = false;
      else
        throw ConfigError("kinect option " + name + ": expected true or false, got '" + value + "'");
      return;
    }
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
    }
    if (used == 0 || used != value.size() || !std::isfinite(v))
      throw ConfigError("kinect option " + name + ": expected a number, got '" + value + "'");
    *f.number = v;
    return;
  }
  throw ConfigError("unknown kinect option '" + name + "'; accepted: " + accepted);
}

void validate_kinect(const KinectSetting& s) {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw ConfigError("kinect option " + what);
  };
  need(s.baseline_m > 0 && s.ir_focal_px > 0 && s.subpixel > 0, "baseline_m, ir_focal_px and subpixel must be > 0");
  need(s.lateral_px >= 0 && s.read_noise_e >= 0 && s.edge_px >= 0 && s.edge_jump > 0 && s.fattening_px >= 0 &&
           s.fattening_px <= 16,
       "lateral_px, read_noise_e, edge_px must be >= 0, fattening_px in [0, 16] and edge_jump > 0");
  need(s.grazing_start_deg >= 0 && s.grazing_end_deg > s.grazing_start_deg && s.grazing_end_deg <= 90,
       "grazing: need 0 <= grazing_start_deg < grazing_end_deg <= 90");
  for (double p : {s.dark_dropout, s.specular_dropout, s.edge_dropout})
    need(p >= 0 && p <= 1, "dark_dropout, specular_dropout and edge_dropout are probabilities in [0, 1]");
  need(s.highlight_deg >= 0 && s.highlight_deg <= 90, "highlight_deg must be in [0, 90]");
  need(s.min_depth >= 0 && s.max_depth > s.min_depth, "need 0 <= min_depth < max_depth");
  need(s.border_top_px >= 0 && s.border_bottom_px >= 0 && s.border_left_px >= 0 && s.border_right_px >= 0,
       "border_*_px must be >= 0");
  need(s.full_well_e > 0 && s.gamma > 0, "full_well_e and gamma must be > 0");
  need(s.optical_blur_px >= 0 && s.optical_blur_px <= 5, "optical_blur_px must be in [0, 5]");
  need(s.reference_exposure_s > 0 && s.max_exposure_s >= s.reference_exposure_s && s.max_gain >= 1,
       "need reference_exposure_s > 0, max_exposure_s >= reference_exposure_s and max_gain >= 1");
  need(s.blur_sample_px > 0 && s.readout_s >= 0, "blur_sample_px must be > 0 and readout_s >= 0");
  need(s.ir_offset_m >= 0 && s.ir_offset_m < 0.5 && std::abs(s.registration_dx_px) <= 50 &&
           std::abs(s.registration_dy_px) <= 50,
       "need 0 <= ir_offset_m < 0.5 and |registration_d?_px| <= 50");
  // The shift is the error of the driver's IR-to-colour registration, so it needs the IR camera: without one the
  // depth is already on the colour grid, and registering it again would apply the lens distortion twice.
  need((s.registration_dx_px == 0 && s.registration_dy_px == 0) || s.ir_offset_m > 0,
       "registration_dx_px / registration_dy_px need ir_offset_m > 0 (the registration they shift is the IR camera's)");
  need(s.depth_readout_s >= 0 && std::abs(s.depth_scale_error) < 0.5 && std::abs(s.depth_radial_error) < 0.5,
       "need depth_readout_s >= 0 and |depth_scale_error|, |depth_radial_error| < 0.5");
  need(s.correlated_noise_fraction >= 0 && s.correlated_noise_fraction <= 1 && s.noise_correlation_px > 0 &&
           s.noise_correlation_px <= 32,
       "correlated_noise_fraction must be in [0, 1] and noise_correlation_px in (0, 32]");
  need(s.groundtruth_noise_m >= 0 && s.groundtruth_noise_deg >= 0 && s.calibration_error_m >= 0 &&
           s.calibration_error_deg >= 0,
       "ground-truth noise and calibration errors must be >= 0");
  need(s.colour_jitter_s >= 0 && s.depth_jitter_s >= 0 && s.groundtruth_rate_hz >= 0,
       "jitters and groundtruth_rate_hz must be >= 0");
}

std::string describe_kinect(const KinectSetting& s) {
  KinectSetting copy = s, defaults;
  const auto fields = kinect_fields(copy), reference = kinect_fields(defaults);
  std::string out;
  for (size_t i = 0; i < fields.size(); ++i) {
    std::string text;
    if (fields[i].flag && *fields[i].flag != *reference[i].flag) text = *fields[i].flag ? "true" : "false";
    if (fields[i].number && *fields[i].number != *reference[i].number) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.6g", *fields[i].number);
      text = buf;
    }
    if (!text.empty()) out += std::string(out.empty() ? "" : " ") + fields[i].name + "=" + text;
  }
  return out;
}

}  // namespace rgbd::synth
