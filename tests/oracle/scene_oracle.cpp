#include "oracle/scene_oracle.h"

namespace mv::oracle {

OracleScene oracleScene(const std::string& kernel, double threshold, const std::vector<Ball>& balls)
{
    OracleScene out;
    out.kernel = kernel;
    out.threshold = threshold;
    for (const Ball& b : balls) {
        OracleBall o;
        o.center = {b.center.x(), b.center.y(), b.center.z()};
        o.radius = b.radius;
        o.density = b.density;
        o.halfAxis = {b.axis.x(), b.axis.y(), b.axis.z()};
        out.balls.push_back(o);
    }
    return out;
}

OracleScene oracleScene(const Scene& scene, int frame)
{
    return oracleScene(scene.kernel, scene.threshold, scene.ballsAtFrame(frame));
}

} // namespace mv::oracle
