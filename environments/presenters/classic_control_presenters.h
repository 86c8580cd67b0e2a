// Presenters of the Gymnasium classic-control five (environments/classic_*.h), drawn as Gymnasium
// draws them: CartPole-v1 a cart and its pole over ±2.4 m (cart_with_links.h), the two mountain cars
// on the hill sin(3p) with the goal flag, Acrobot-v1 hanging from its pivot (θ1 = 0 down) under the
// line its tip must cross, Pendulum-v1 upright at θ = 0 with the last torque as an arc.
#pragma once

#include "core/component.h"
#include "environments/classic_acrobot.h"
#include "environments/classic_cart_pole.h"
#include "environments/classic_mountain_car.h"
#include "environments/classic_mountain_car_continuous.h"
#include "environments/classic_pendulum.h"
#include "environments/presenters/presenter.h"

namespace rlbridge {

class CartPoleV1Presenter final : public Presenter {
 public:
  explicit CartPoleV1Presenter(const Component& environment);
  void Draw(cairo_t* cr, double width, double height) override;

 private:
  const CartPoleV1& cart_pole_;
};

// Both mountain cars: the same hill, goal (0.5 and 0.45) and car.
class GymnasiumMountainCarPresenter final : public Presenter {
 public:
  explicit GymnasiumMountainCarPresenter(const Component& environment);
  void Draw(cairo_t* cr, double width, double height) override;

 private:
  const MountainCarV0* discrete_;
  const MountainCarContinuousV0* continuous_;
};

class AcrobotV1Presenter final : public Presenter {
 public:
  explicit AcrobotV1Presenter(const Component& environment);
  void Draw(cairo_t* cr, double width, double height) override;

 private:
  const AcrobotV1& acrobot_;
};

class PendulumV1Presenter final : public Presenter {
 public:
  explicit PendulumV1Presenter(const Component& environment);
  void Draw(cairo_t* cr, double width, double height) override;

 private:
  const PendulumV1& pendulum_;
};

}  // namespace rlbridge
