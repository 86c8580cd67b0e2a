#include "environments/presenters/classic_control_presenters.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "environments/presenters/cart_with_links.h"
#include "environments/presenters/world_view.h"

namespace rlbridge {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr Colour kTrackColour{0.35, 0.35, 0.35};
constexpr Colour kGroundColour{0.55, 0.45, 0.30};
constexpr Colour kCarColour{0.85, 0.20, 0.15};
constexpr Colour kWheelColour{0.1, 0.1, 0.1};
constexpr Colour kFlagColour{0.30, 0.70, 0.35};
constexpr Colour kLinkColour{0.0, 0.8, 0.8};  // Gymnasium's acrobot links (0, 204, 204)
constexpr Colour kJointColour{0.8, 0.8, 0.0};  // and joints (204, 204, 0)
constexpr Colour kRodColour{0.8, 0.3, 0.3};   // Gymnasium's pendulum rod (204, 77, 77)
constexpr Colour kTorqueColour{0.2, 0.2, 0.2};
constexpr Colour kReferenceColour{0.75, 0.75, 0.75};

// CartPole-v1's picture (Gymnasium's cartpole.py render: cart 50 x 30 px on a 600 px, 4.8 m world).
constexpr double kCartWidth = 0.4, kCartHeight = 0.24;  // m
constexpr double kPoleLength = 2 * CartPoleV1::kHalfLength;

// The mountain cars' picture.
constexpr int kHillSegments = 120;
constexpr double kCarLength = 0.2, kCarHeight = 0.09, kWheelRadius = 0.035;
constexpr double kFlagHeight = 0.25, kFlagWidth = 0.1;
constexpr double kGroundPixels = 3, kPolePixels = 2;

constexpr double kLinkPixels = 8, kJointPixels = 5, kReferencePixels = 1.5, kRodPixels = 12, kTorquePixels = 3;

}  // namespace

CartPoleV1Presenter::CartPoleV1Presenter(const Component& environment)
    : cart_pole_(PresentedAs<CartPoleV1>(environment, "CartPole-v1")) {}

void CartPoleV1Presenter::Draw(cairo_t* cr, double width, double height) {
  const double reach = 2 * CartPoleV1::kXThreshold;
  WorldView view(cr, {.min_x = -reach / 2 - kCartWidth, .min_y = -0.6, .max_x = reach / 2 + kCartWidth, .max_y = 1.4},
                 width, height);
  const double angles[1] = {cart_pole_.Theta()}, lengths[1] = {kPoleLength};
  DrawCartWithLinks(cr, view,
                    {.track_min_x = -CartPoleV1::kXThreshold, .track_max_x = CartPoleV1::kXThreshold,
                     .cart_x = cart_pole_.X(), .cart_width = kCartWidth, .cart_height = kCartHeight,
                     .limit_angle = CartPoleV1::kThetaThreshold, .limit_length = kPoleLength,
                     .angles = angles, .lengths = lengths});
  char caption[64];
  std::snprintf(caption, sizeof caption, "x %+.2f m   θ %+.1f°", cart_pole_.X(), cart_pole_.Theta() * 180 / kPi);
  view.Caption(caption);
}

GymnasiumMountainCarPresenter::GymnasiumMountainCarPresenter(const Component& environment)
    : discrete_(dynamic_cast<const MountainCarV0*>(&environment)),
      continuous_(dynamic_cast<const MountainCarContinuousV0*>(&environment)) {
  if (!discrete_ && !continuous_)
    throw std::invalid_argument("MountainCar presenter: the component given is not a Gymnasium mountain car");
}

void GymnasiumMountainCarPresenter::Draw(cairo_t* cr, double width, double height) {
  const double left = MountainCarV0::kMinPosition, right = MountainCarV0::kMaxPosition;
  const double margin = 0.1 * (right - left);
  WorldView view(cr, {.min_x = left - margin, .min_y = -1.1, .max_x = right + margin, .max_y = 1.1 + kFlagHeight},
                 width, height);
  const auto hill = [](double p) { return std::sin(3 * p); };
  const double p = discrete_ ? discrete_->Position() : continuous_->Position();
  const double v = discrete_ ? discrete_->Velocity() : continuous_->Velocity();
  const double goal = discrete_ ? MountainCarV0::kGoalPosition : MountainCarContinuousV0::kGoalPosition;

  SetColour(cr, kGroundColour);
  view.SetLineWidthPixels(kGroundPixels);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (int i = 0; i <= kHillSegments; ++i) {
    const double x = left + (right - left) * i / kHillSegments;
    i == 0 ? cairo_move_to(cr, x, hill(x)) : cairo_line_to(cr, x, hill(x));
  }
  cairo_stroke(cr);

  SetColour(cr, kFlagColour);
  view.SetLineWidthPixels(kPolePixels);
  cairo_move_to(cr, goal, hill(goal));
  cairo_line_to(cr, goal, hill(goal) + kFlagHeight);
  cairo_stroke(cr);
  cairo_move_to(cr, goal, hill(goal) + kFlagHeight);
  cairo_line_to(cr, goal + kFlagWidth, hill(goal) + kFlagHeight - kFlagWidth / 3);
  cairo_line_to(cr, goal, hill(goal) + kFlagHeight - 2 * kFlagWidth / 3);
  cairo_close_path(cr);
  cairo_fill(cr);

  // The car stands on the slope, turned by the hill's angle at its position.
  cairo_save(cr);
  cairo_translate(cr, p, hill(p));
  cairo_rotate(cr, std::atan(3 * std::cos(3 * p)));
  SetColour(cr, kCarColour);
  cairo_rectangle(cr, -kCarLength / 2, kWheelRadius, kCarLength, kCarHeight);
  cairo_fill(cr);
  SetColour(cr, kWheelColour);
  for (double wheel_x : {-kCarLength / 3, kCarLength / 3}) {
    cairo_arc(cr, wheel_x, kWheelRadius, kWheelRadius, 0, 2 * kPi);
    cairo_fill(cr);
  }
  cairo_restore(cr);

  char caption[64];
  std::snprintf(caption, sizeof caption, "p %+.3f   v %+.4f", p, v);
  view.Caption(caption);
}

AcrobotV1Presenter::AcrobotV1Presenter(const Component& environment)
    : acrobot_(PresentedAs<AcrobotV1>(environment, "Acrobot-v1")) {}

void AcrobotV1Presenter::Draw(cairo_t* cr, double width, double height) {
  constexpr double kHalfSide = 2.2;  // Gymnasium's bound: both links plus 0.2 m
  WorldView view(cr, {.min_x = -kHalfSide, .min_y = -kHalfSide, .max_x = kHalfSide, .max_y = kHalfSide}, width, height);
  const auto& s = acrobot_.InternalState();
  const double l1 = AcrobotV1::kLinkLength1, l2 = AcrobotV1::kLinkLength2;
  // θ1 = 0 hangs straight down; θ2 is relative to link 1.
  const double elbow_x = l1 * std::sin(s[0]), elbow_y = -l1 * std::cos(s[0]);
  const double tip_x = elbow_x + l2 * std::sin(s[0] + s[1]), tip_y = elbow_y - l2 * std::cos(s[0] + s[1]);

  // The episode ends when the tip is above this line, one link above the pivot.
  SetColour(cr, kReferenceColour);
  view.SetLineWidthPixels(kReferencePixels);
  cairo_move_to(cr, -kHalfSide, l1);
  cairo_line_to(cr, kHalfSide, l1);
  cairo_stroke(cr);

  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  view.SetLineWidthPixels(kLinkPixels);
  SetColour(cr, kLinkColour);
  cairo_move_to(cr, 0, 0);
  cairo_line_to(cr, elbow_x, elbow_y);
  cairo_line_to(cr, tip_x, tip_y);
  cairo_stroke(cr);
  SetColour(cr, kJointColour);
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, std::pair{elbow_x, elbow_y}}) {
    cairo_arc(cr, x, y, view.Pixels(kJointPixels), 0, 2 * kPi);
    cairo_fill(cr);
  }

  char caption[64];
  std::snprintf(caption, sizeof caption, "tip height %+.2f m", tip_y);
  view.Caption(caption);
}

PendulumV1Presenter::PendulumV1Presenter(const Component& environment)
    : pendulum_(PresentedAs<PendulumV1>(environment, "Pendulum-v1")) {}

void PendulumV1Presenter::Draw(cairo_t* cr, double width, double height) {
  constexpr double kHalfSide = 2.2;  // Gymnasium's bound
  WorldView view(cr, {.min_x = -kHalfSide, .min_y = -kHalfSide, .max_x = kHalfSide, .max_y = kHalfSide}, width, height);
  const double theta = pendulum_.Angle(), length = PendulumV1::kLength;

  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  SetColour(cr, kRodColour);
  view.SetLineWidthPixels(kRodPixels);
  cairo_move_to(cr, 0, 0);
  // Gymnasium's picture: positive θ (and positive torque) turn counter-clockwise.
  cairo_line_to(cr, -length * std::sin(theta), length * std::cos(theta));
  cairo_stroke(cr);

  // The last torque as an arc around the pivot, its length proportional to |u| (a full half turn
  // at the maximum), counter-clockwise for positive u as Gymnasium's arrow image shows it.
  const double torque = pendulum_.LastTorque();
  if (torque != 0) {
    const double sweep = kPi * std::abs(torque) / PendulumV1::kMaxTorque;
    SetColour(cr, kTorqueColour);
    view.SetLineWidthPixels(kTorquePixels);
    if (torque > 0)
      cairo_arc(cr, 0, 0, 0.4, kPi / 2, kPi / 2 + sweep);
    else
      cairo_arc_negative(cr, 0, 0, 0.4, kPi / 2, kPi / 2 - sweep);
    cairo_stroke(cr);
  }
  SetColour(cr, kWheelColour);
  cairo_arc(cr, 0, 0, view.Pixels(kJointPixels), 0, 2 * kPi);
  cairo_fill(cr);

  char caption[64];
  std::snprintf(caption, sizeof caption, "θ %+.1f°   u %+.2f", std::remainder(theta, 2 * kPi) * 180 / kPi, torque);
  view.Caption(caption);
}

}  // namespace rlbridge

RLBRIDGE_REGISTER_PRESENTER(rlbridge::CartPoleV1Presenter, "CartPole-v1");
RLBRIDGE_REGISTER_PRESENTER(rlbridge::GymnasiumMountainCarPresenter, "MountainCar-v0");
RLBRIDGE_REGISTER_PRESENTER(rlbridge::GymnasiumMountainCarPresenter, "MountainCarContinuous-v0");
RLBRIDGE_REGISTER_PRESENTER(rlbridge::AcrobotV1Presenter, "Acrobot-v1");
RLBRIDGE_REGISTER_PRESENTER(rlbridge::PendulumV1Presenter, "Pendulum-v1");
