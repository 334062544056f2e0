// scene/scene.hpp: the model, camera and projection matrices and the normal
// matrix, against ShaderLabWeb's formulas worked out by hand.
#include "scene/scene.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/mat4x4.hpp>

#include "test_support.hpp"

namespace glint {
namespace {

using test::near3;

void expect_mat4_near(const glm::dmat4& actual, const glm::dmat4& expected, double eps = 1e-12) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(actual[c][r], expected[c][r], eps) << "column " << c << " row " << r;
}

glm::dvec3 apply(const glm::dmat4& m, const glm::dvec3& p) {
    const glm::dvec4 q = m * glm::dvec4(p, 1.0);
    return glm::dvec3(q) / q.w;
}

ModelTransform trs() {
    ModelTransform t;
    t.position = {1.0, 2.0, 3.0};
    t.rotation_axis = {0.0, 0.0, 1.0};
    t.rotation_angle_deg = 90.0;
    t.scale = {2.0, 3.0, 4.0};
    return t;
}

TEST(ModelTransformTest, DefaultIsIdentity) { expect_mat4_near(ModelTransform{}.matrix(), glm::dmat4(1.0)); }

TEST(ModelTransformTest, ScaleThenRotateThenTranslate) {
    const glm::dmat4 m = trs().matrix();
    // (1,0,0) -S-> (2,0,0) -Rz90-> (0,2,0) -T-> (1,4,3).
    EXPECT_TRUE(near3(apply(m, {1.0, 0.0, 0.0}), {1.0, 4.0, 3.0}));
    // (0,1,0) -S-> (0,3,0) -Rz90-> (-3,0,0) -T-> (-2,2,3).
    EXPECT_TRUE(near3(apply(m, {0.0, 1.0, 0.0}), {-2.0, 2.0, 3.0}));
    // (0,0,1) -S-> (0,0,4) -Rz90-> (0,0,4) -T-> (1,2,7).
    EXPECT_TRUE(near3(apply(m, {0.0, 0.0, 1.0}), {1.0, 2.0, 7.0}));
}

TEST(ModelTransformTest, MatrixEqualsTRS) {
    glm::dmat4 T(1.0), R(1.0), S(1.0);
    T[3] = {1.0, 2.0, 3.0, 1.0};
    R[0] = {0.0, 1.0, 0.0, 0.0};   // x -> y
    R[1] = {-1.0, 0.0, 0.0, 0.0};  // y -> -x
    S[0][0] = 2.0;
    S[1][1] = 3.0;
    S[2][2] = 4.0;
    expect_mat4_near(trs().matrix(), T * R * S);
}

TEST(ModelTransformTest, RotationAxisIsNormalised) {
    ModelTransform t = trs();
    t.rotation_axis = {0.0, 0.0, 5.0};
    expect_mat4_near(t.matrix(), trs().matrix());
}

Camera elevated_camera() {
    Camera c;
    c.position = {1.0, 4.0, 5.0};
    c.target = {1.0, 1.0, 1.0};  // eye - target = (0,3,4)
    return c;
}

TEST(CameraTest, CameraToWorldColumns) {
    // ez = (0,3,4)/5 = (0,0.6,0.8); ex = normalize((0,1,0) x ez) = normalize((0.8,0,0)) = (1,0,0);
    // ey = ez x ex = (0,0.8,-0.6); last column the eye.
    const glm::dmat4 c = elevated_camera().camera_to_world();
    glm::dmat4 expected(1.0);
    expected[0] = {1.0, 0.0, 0.0, 0.0};
    expected[1] = {0.0, 0.8, -0.6, 0.0};
    expected[2] = {0.0, 0.6, 0.8, 0.0};
    expected[3] = {1.0, 4.0, 5.0, 1.0};
    expect_mat4_near(c, expected);
}

TEST(CameraTest, CameraToWorldFromTheSide) {
    // Eye (4,0,4): ez = (s,0,s), ex = (0,1,0) x ez = (s,0,-s), ey = ez x ex = (0,1,0), s = 1/sqrt2.
    Camera cam;
    cam.position = {4.0, 0.0, 4.0};
    const double s = 1.0 / std::sqrt(2.0);
    const glm::dmat4 c = cam.camera_to_world();
    EXPECT_TRUE(near3(glm::dvec3(c[0]), {s, 0.0, -s}));
    EXPECT_TRUE(near3(glm::dvec3(c[1]), {0.0, 1.0, 0.0}));
    EXPECT_TRUE(near3(glm::dvec3(c[2]), {s, 0.0, s}));
    EXPECT_TRUE(near3(glm::dvec3(c[3]), {4.0, 0.0, 4.0}));
}

TEST(CameraTest, ViewIsInverseOfCameraToWorld) {
    const Camera cam = elevated_camera();
    expect_mat4_near(cam.view() * cam.camera_to_world(), glm::dmat4(1.0));
    // The eye goes to the origin, the target 5 units down -z.
    EXPECT_TRUE(near3(apply(cam.view(), cam.position), {0.0, 0.0, 0.0}));
    EXPECT_TRUE(near3(apply(cam.view(), cam.target), {0.0, 0.0, -5.0}));
}

TEST(CameraTest, PerspectiveProjection) {
    Camera cam;
    cam.projection = Projection::perspective;
    cam.perspective_fov_deg = 90.0;  // f = cot 45 = 1
    cam.near_plane = 1.0;
    cam.far_plane = 3.0;
    glm::dmat4 expected(0.0);
    expected[0][0] = 1.0 / 2.0;         // f / aspect
    expected[1][1] = 1.0;               // f
    expected[2][2] = -(1.0 + 3.0) / 2.0;  // -(n+f)/(f-n)
    expected[2][3] = -1.0;
    expected[3][2] = -2.0 * 1.0 * 3.0 / 2.0;  // -2nf/(f-n)
    expect_mat4_near(cam.projection_matrix(2.0), expected);
}

TEST(CameraTest, PerspectiveFocalLengthIsCotangentOfHalfFov) {
    Camera cam;
    cam.perspective_fov_deg = 60.0;  // cot 30 = sqrt 3
    const glm::dmat4 p = cam.projection_matrix(1.0);
    EXPECT_NEAR(p[0][0], std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(p[1][1], std::sqrt(3.0), 1e-12);
}

TEST(CameraTest, PerspectiveMapsNearAndFarToMinusOneAndOne) {
    Camera cam;
    cam.near_plane = 0.5;
    cam.far_plane = 10.0;
    const glm::dmat4 p = cam.projection_matrix(1.5);
    EXPECT_NEAR(apply(p, {0.0, 0.0, -0.5}).z, -1.0, 1e-12);
    EXPECT_NEAR(apply(p, {0.0, 0.0, -10.0}).z, 1.0, 1e-12);
}

TEST(CameraTest, OrthographicIsShaderLabWebsDiagonal) {
    Camera cam;
    cam.projection = Projection::orthographic;
    cam.orthographic_fov = 3.0;  // view height; width = 3 * aspect 2 = 6
    cam.near_plane = 1.0;
    cam.far_plane = 5.0;
    glm::dmat4 expected(0.0);
    expected[0][0] = 2.0 / 6.0;
    expected[1][1] = 2.0 / 3.0;
    expected[2][2] = -2.0 / 4.0;
    expected[3][3] = 1.0;
    expect_mat4_near(cam.projection_matrix(2.0), expected);
}

TEST(SceneTest, ProjectionUsesImageAspect) {
    Scene s;
    s.width = 200;
    s.height = 100;
    s.camera.perspective_fov_deg = 90.0;
    EXPECT_DOUBLE_EQ(s.aspect(), 2.0);
    EXPECT_NEAR(s.projection_matrix()[0][0], 0.5, 1e-12);
}

TEST(SceneTest, NormalMatrixIsInverseTransposeOfUpper3x3) {
    // mat3(M) = R S with R = Rz(90), S = diag(2,3,4); (R S)^-T = R S^-1 since R is orthonormal.
    // Columns: R*(1/2,0,0) = (0,1/2,0), R*(0,1/3,0) = (-1/3,0,0), R*(0,0,1/4) = (0,0,1/4).
    Scene s;
    s.model = trs();
    const glm::dmat3 n = s.normal_matrix();
    EXPECT_TRUE(near3(n[0], {0.0, 0.5, 0.0}));
    EXPECT_TRUE(near3(n[1], {-1.0 / 3.0, 0.0, 0.0}));
    EXPECT_TRUE(near3(n[2], {0.0, 0.0, 0.25}));
}

}  // namespace
}  // namespace glint
