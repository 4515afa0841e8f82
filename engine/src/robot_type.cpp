#include <formsim/engine/robot_type.hpp>

namespace formsim::engine {

RobotTypeDef amigoBotType() { return RobotTypeDef{}; }

RobotTypeDef pioneer3dxType() {
  RobotTypeDef type;
  type.name = "pioneer3dx";
  type.length = 0.455;
  type.width = 0.381;
  type.mass = 9.0;
  type.wheelDiameter = 0.195;
  type.wheelBase = 0.33;
  type.axleOffset = -0.04;  // the Pioneer's axle sits a little behind the chassis centre
  type.maxWheelSpeed = 1.2;
  type.motorTorque = 1.2;
  type.wheelInertia = 1.5e-3;
  type.encoderTicksPerRev = 19100;  // 500-tick encoder behind a 38.2:1 gearbox
  return type;
}

}  // namespace formsim::engine
