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

std::string ballsCsvHeader(bool axes)
{
    return std::string("frame,ball,x,y,z,radius,density,weight,set") + (axes ? ",axis_x,axis_y,axis_z" : "") + '\n';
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

void appendBallRows(std::string& csv, const FrameResult& f, bool axes)
{
    for (size_t i = 0; i < f.balls.size(); ++i) {
        const BallResult& b = f.balls[i];
        csv += std::to_string(f.frame) + ',' + std::to_string(i) + ',' + exactNumber(b.ball.center.x()) + ',' +
               exactNumber(b.ball.center.y()) + ',' + exactNumber(b.ball.center.z()) + ',' +
               exactNumber(b.ball.radius) + ',' + exactNumber(b.ball.density) + ',' + exactNumber(b.weight) + ',' +
               std::to_string(b.set);
        if (axes)
            csv += ',' + exactNumber(b.ball.axis.x()) + ',' + exactNumber(b.ball.axis.y()) + ',' +
                   exactNumber(b.ball.axis.z());
        csv += '\n';
    }
}

} // namespace mv
