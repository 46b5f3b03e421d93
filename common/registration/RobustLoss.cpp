#include "registration/RobustLoss.hpp"

#include <ceres/loss_function.h>

#include <cmath>

namespace ariadne::registration {

std::string ToString(RobustLoss loss) {
    switch (loss) {
        case RobustLoss::kNone:
            return "none";
        case RobustLoss::kHuber:
            return "huber";
        case RobustLoss::kCauchy:
            return "cauchy";
    }
    return "unknown";
}

bool ParseRobustLoss(const std::string& name, RobustLoss& loss) {
    for (RobustLoss l : {RobustLoss::kNone, RobustLoss::kHuber, RobustLoss::kCauchy}) {
        if (name == ToString(l)) {
            loss = l;
            return true;
        }
    }
    return false;
}

double RobustWeight(RobustLoss loss, double residual_m, double scale_m) {
    const double r = std::abs(residual_m);
    switch (loss) {
        case RobustLoss::kNone:
            return 1.0;
        case RobustLoss::kHuber:
            return r <= scale_m ? 1.0 : scale_m / r;
        case RobustLoss::kCauchy:
            return 1.0 / (1.0 + (r * r) / (scale_m * scale_m));
    }
    return 1.0;
}

std::unique_ptr<ceres::LossFunction> MakeCeresLoss(RobustLoss loss, double scale_m) {
    switch (loss) {
        case RobustLoss::kNone:
            return nullptr;
        case RobustLoss::kHuber:
            return std::make_unique<ceres::HuberLoss>(scale_m);
        case RobustLoss::kCauchy:
            return std::make_unique<ceres::CauchyLoss>(scale_m);
    }
    return nullptr;
}

}  // namespace ariadne::registration
