// Unity's frame (left-handed, y up, metres) to the library's (right-handed, z up, millimetres).
// Swapping y and z is a reflection S: positions map by S and scale by 1000; a rotation R maps to
// S R S, whose quaternion is (w, -S v); and a right-hand angle about S a is minus Unity's about a.
namespace KinematicJoints.Unity
{
    public struct UnityVector
    {
        public double x, y, z;
        public UnityVector(double x, double y, double z) { this.x = x; this.y = y; this.z = z; }
    }

    public struct UnityRotation
    {
        public double x, y, z, w;
        public UnityRotation(double x, double y, double z, double w) { this.x = x; this.y = y; this.z = z; this.w = w; }
        public static UnityRotation Identity { get { return new UnityRotation(0, 0, 0, 1); } }
    }

    public static class UnityFrames
    {
        public const double MillimetresPerMetre = 1000.0;

        public static Vec3 Position(UnityVector p) { return new Vec3(p.x * MillimetresPerMetre, p.z * MillimetresPerMetre, p.y * MillimetresPerMetre); }
        public static UnityVector Position(Vec3 p) { return new UnityVector(p.X / MillimetresPerMetre, p.Z / MillimetresPerMetre, p.Y / MillimetresPerMetre); }
        public static Vec3 Direction(UnityVector d) { return new Vec3(d.x, d.z, d.y); }
        public static UnityVector Direction(Vec3 d) { return new UnityVector(d.X, d.Z, d.Y); }
        public static Quat Rotation(UnityRotation q) { return new Quat(-q.x, -q.z, -q.y, q.w); }
        public static UnityRotation Rotation(Quat q) { return new UnityRotation(-q.X, -q.Z, -q.Y, q.W); }
        public static Pose Pose(UnityVector position, UnityRotation rotation) { return new Pose(Position(position), Rotation(rotation)); }

        // Joint values: revolute angles change sign (degrees both sides); prismatic metres become millimetres.
        public static double JointValue(int jointType, double unityValue)
        {
            return jointType == JointType.Prismatic ? unityValue * MillimetresPerMetre : -unityValue;
        }

        public static double UnityJointValue(int jointType, double libraryValue)
        {
            return jointType == JointType.Prismatic ? libraryValue / MillimetresPerMetre : -libraryValue;
        }

        // Limits keep lower <= upper after the sign change.
        public static void Limits(int jointType, double unityLower, double unityUpper, out double lower, out double upper)
        {
            double a = JointValue(jointType, unityLower), b = JointValue(jointType, unityUpper);
            lower = a < b ? a : b;
            upper = a < b ? b : a;
        }
    }
}
