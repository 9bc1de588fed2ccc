#include "core/sim/ode_robot.h"

#include "core/robot/kinematics.h"

namespace sg {

Eigen::Vector3d to_eigen(const dReal* v) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Matrix3d rotation_to_eigen(const dReal* r) {
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

// ODE keeps pointers into the vertex and index arrays: they live as long as the data, which is
// destroyed after the world's space (and with it the geoms) is.
struct OdeRobot::TriMeshData {
  std::vector<double> vertices;
  std::vector<dTriIndex> indices;
  dTriMeshDataID id = nullptr;
  explicit TriMeshData(const TriangleMesh& mesh) {
    for (const Eigen::Vector3d& v : mesh.vertices)
      vertices.insert(vertices.end(), {v.x(), v.y(), v.z()});
    for (const auto& t : mesh.triangles) indices.insert(indices.end(), {t[0], t[1], t[2]});
    id = dGeomTriMeshDataCreate();
    dGeomTriMeshDataBuildDouble(id, vertices.data(), 3 * sizeof(double),
                                static_cast<int>(mesh.vertices.size()), indices.data(),
                                static_cast<int>(indices.size()), 3 * sizeof(dTriIndex));
  }
  ~TriMeshData() { dGeomTriMeshDataDestroy(id); }
  TriMeshData(const TriMeshData&) = delete;
  TriMeshData& operator=(const TriMeshData&) = delete;
};

namespace {

void to_ode(const Eigen::Matrix3d& m, dMatrix3 r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i * 4 + j] = m(i, j);
    r[i * 4 + 3] = 0;
  }
}

dGeomID make_geom(dSpaceID space, const CollisionShape& s,
                  std::vector<std::shared_ptr<OdeRobot::TriMeshData>>& trimeshes) {
  switch (s.kind) {
    case CollisionShape::Kind::Mesh:
      trimeshes.push_back(std::make_shared<OdeRobot::TriMeshData>(*s.mesh));
      return dCreateTriMesh(space, trimeshes.back()->id, nullptr, nullptr, nullptr);
    case CollisionShape::Kind::Box:
      return dCreateBox(space, s.size.x(), s.size.y(), s.size.z());
    case CollisionShape::Kind::Sphere:
      return dCreateSphere(space, s.size.x());
    case CollisionShape::Kind::Cylinder:
      return dCreateCylinder(space, s.size.x(), s.size.z());
  }
  return nullptr;
}

}  // namespace

void OdeRobot::build(dWorldID world, dSpaceID space, const RobotModel& robot, double mass_scale) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.joints.size());
  const std::vector<Eigen::Isometry3d> pose =
      forward_kinematics(robot, zero, Eigen::Isometry3d::Identity());
  total_mass = 0;
  for (size_t i = 0; i < robot.links.size(); ++i) {
    const RobotLink& link = robot.links[i];
    dBodyID b = dBodyCreate(world);
    dMass m;
    const Eigen::Matrix3d& in = link.inertia;
    dMassSetParameters(&m, link.mass, 0, 0, 0, in(0, 0), in(1, 1), in(2, 2), in(0, 1), in(0, 2),
                       in(1, 2));
    dMassAdjust(&m, link.mass * mass_scale);
    dBodySetMass(b, &m);
    total_mass += link.mass * mass_scale;
    bodies.push_back(b);
    link_com.push_back(link.com);
    for (const CollisionShape& s : link.shapes) {
      dGeomID g = make_geom(space, s, trimeshes);
      dGeomSetBody(g, b);
      // Geom offsets are relative to the body, which sits at the link's centre of mass.
      const Eigen::Vector3d offset = s.origin.translation() - link.com;
      dGeomSetOffsetPosition(g, offset.x(), offset.y(), offset.z());
      dMatrix3 r;
      to_ode(s.origin.linear(), r);
      dGeomSetOffsetRotation(g, r);
      dGeomSetData(g, reinterpret_cast<void*>(static_cast<intptr_t>(geoms.size() + 1)));
      geoms.push_back(g);
      geom_link.push_back(static_cast<int>(i));
    }
  }
  place(pose);
  for (const RobotJoint& j : robot.joints) {
    dJointID h = dJointCreateHinge(world, nullptr);
    // (child, parent): ODE then measures the child's rotation about the axis, our convention.
    dJointAttach(h, bodies[j.child_link], bodies[j.parent_link]);
    const Eigen::Isometry3d& child = pose[j.child_link];
    const Eigen::Vector3d anchor = child.translation();
    const Eigen::Vector3d axis = child.linear() * j.axis;
    dJointSetHingeAnchor(h, anchor.x(), anchor.y(), anchor.z());
    dJointSetHingeAxis(h, axis.x(), axis.y(), axis.z());
    if (j.limited) {
      dJointSetHingeParam(h, dParamLoStop, j.lower);
      dJointSetHingeParam(h, dParamHiStop, j.upper);
    }
    // The servo's motor (see Simulation::apply_servos): a velocity motor made soft by the
    // back-EMF, CFM = 1 / b. Until the first servo update it holds still.
    dJointSetHingeParam(h, dParamVel, 0);
    dJointSetHingeParam(h, dParamFMax, j.servo.max_torque);
    dJointSetHingeParam(h, dParamCFM, 1.0 / servo_damping(j.servo));
    hinges.push_back(h);
    // The gearbox's Coulomb friction, as a second, hard motor on the same axis aiming at zero
    // speed with the friction torque as its limit: ODE applies it implicitly, so a joint
    // below the friction torque holds still rather than creeping.
    if (j.servo.friction > 0) {
      dJointID f = dJointCreateAMotor(world, nullptr);
      dJointAttach(f, bodies[j.child_link], bodies[j.parent_link]);
      dJointSetAMotorMode(f, dAMotorUser);
      dJointSetAMotorNumAxes(f, 1);
      dJointSetAMotorAxis(f, 0, 1, axis.x(), axis.y(), axis.z());
      dJointSetAMotorParam(f, dParamVel, 0);
      dJointSetAMotorParam(f, dParamFMax, j.servo.friction);
      gearbox_friction.push_back(f);
    }
  }
}

void OdeRobot::place(const std::vector<Eigen::Isometry3d>& link_poses) {
  for (size_t i = 0; i < bodies.size(); ++i) {
    const Eigen::Vector3d p = link_poses[i] * link_com[i];
    dBodySetPosition(bodies[i], p.x(), p.y(), p.z());
    dMatrix3 r;
    to_ode(link_poses[i].linear(), r);
    dBodySetRotation(bodies[i], r);
    dBodySetLinearVel(bodies[i], 0, 0, 0);
    dBodySetAngularVel(bodies[i], 0, 0, 0);
  }
}

Eigen::Isometry3d OdeRobot::link_pose(int link) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rotation_to_eigen(dBodyGetRotation(bodies[link]));
  t.translation() = to_eigen(dBodyGetPosition(bodies[link])) - t.linear() * link_com[link];
  return t;
}

double OdeRobot::hinge_angle(int joint) const {
  return dJointGetHingeAngle(hinges[joint]);
}
double OdeRobot::hinge_rate(int joint) const {
  return dJointGetHingeAngleRate(hinges[joint]);
}

}  // namespace sg
