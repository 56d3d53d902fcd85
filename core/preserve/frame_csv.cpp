#include "preserve/frame_csv.h"

namespace mv {

std::string joinedIndices(const std::vector<uint32_t>& ids)
{
    std::string s;
    for (size_t k = 0; k < ids.size(); ++k) {
        if (k)
            s += ';';
        s += std::to_string(ids[k]);
    }
    return s;
}

std::string setsCsvHeader()
{
    return "frame,set,balls,target,volume,rel_error,mu,evaluations,seconds\n";
}

BallColumns ballColumnsOf(const Scene& scene)
{
    return scene.needsElements() ? BallColumns::Elements
                                 : (scene.hasCapsules() ? BallColumns::Axes : BallColumns::Points);
}

std::string ballsCsvHeader(BallColumns columns)
{
    std::string header = "frame,ball,x,y,z,radius,density,weight,set";
    if (columns != BallColumns::Points)
        header += ",axis_x,axis_y,axis_z";
    if (columns == BallColumns::Elements)
        header += ",type,size_x,size_y,size_z,rotation_w,rotation_x,rotation_y,rotation_z";
    return header + '\n';
}

void appendSetRows(std::string& csv, const FrameResult& f)
{
    for (size_t s = 0; s < f.sets.size(); ++s) {
        const SetResult& r = f.sets[s];
        csv += std::to_string(f.frame) + ',' + std::to_string(s) + ',' + joinedIndices(r.balls) + ',' +
               exactNumber(r.target) + ',' + exactNumber(r.volume) + ',' + exactNumber(r.relativeError()) + ',' +
               exactNumber(r.mu) + ',' + std::to_string(r.evaluations) + ',' + exactNumber(r.seconds) + '\n';
    }
}

void appendBallRows(std::string& csv, const FrameResult& f, BallColumns columns)
{
    for (size_t i = 0; i < f.balls.size(); ++i) {
        const BallResult& b = f.balls[i];
        csv += std::to_string(f.frame) + ',' + std::to_string(i) + ',' + exactNumber(b.ball.center.x()) + ',' +
               exactNumber(b.ball.center.y()) + ',' + exactNumber(b.ball.center.z()) + ',' +
               exactNumber(b.ball.radius) + ',' + exactNumber(b.ball.density) + ',' + exactNumber(b.weight) + ',' +
               std::to_string(b.set);
        if (columns != BallColumns::Points)
            csv += ',' + exactNumber(b.ball.axis.x()) + ',' + exactNumber(b.ball.axis.y()) + ',' +
                   exactNumber(b.ball.axis.z());
        if (columns == BallColumns::Elements) {
            const Eigen::Quaterniond& q = b.ball.rotation;
            csv += std::string(",") + toString(b.ball.type());
            for (double v : {b.ball.size.x(), b.ball.size.y(), b.ball.size.z(), q.w(), q.x(), q.y(), q.z()})
                csv += ',' + exactNumber(v);
        }
        csv += '\n';
    }
}

} // namespace mv
