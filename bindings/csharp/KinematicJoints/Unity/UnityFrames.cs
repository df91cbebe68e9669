// Unity's frame (left-handed, y up) to the library's (right-handed, z up, millimetres), and the one
// place where units convert. Two unit systems meet here, each stated once:
// - the scene's: Transform positions, world points and velocities in Unity's metres (m/s, rad/s);
// - the inspector's: every component field and joint value (anchors, limits, drive values and rates,
//   leads, rod lengths, target points, residuals) in millimetres and degrees, as realvirtual's users
//   know them.
// Swapping y and z is a reflection S: positions map by S (scene positions also scale by 1000); a
// rotation R maps to S R S, whose quaternion is (w, -S v); a right-hand angle about S a is minus
// Unity's about a.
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

        // Scene positions (metres).
        public static Vec3 Position(UnityVector p) { return new Vec3(p.x * MillimetresPerMetre, p.z * MillimetresPerMetre, p.y * MillimetresPerMetre); }
        public static UnityVector Position(Vec3 p) { return new UnityVector(p.X / MillimetresPerMetre, p.Z / MillimetresPerMetre, p.Y / MillimetresPerMetre); }
        // Inspector points (millimetres in a link's frame, Unity's axes): the axes swap, the numbers stay.
        public static Vec3 InspectorPoint(UnityVector p) { return Direction(p); }
        public static UnityVector InspectorPoint(Vec3 p) { return Direction(p); }
        // A scene length (metres) as the inspector shows it, and back.
        public static double InspectorLength(double metres) { return metres * MillimetresPerMetre; }
        public static double SceneLength(double millimetres) { return millimetres / MillimetresPerMetre; }
        public static Vec3 Direction(UnityVector d) { return new Vec3(d.x, d.z, d.y); }
        public static UnityVector Direction(Vec3 d) { return new UnityVector(d.X, d.Z, d.Y); }
        // A velocity, mm/s to m/s, as positions map.
        public static UnityVector Velocity(Vec3 v) { return Position(v); }
        // An angular velocity, deg/s to Unity's rad/s: an axial vector, so the handedness flip that
        // swaps y and z also turns its sign (as rotations' angles turn, JointValue).
        public static UnityVector AngularVelocity(Vec3 w)
        {
            const double radPerDeg = System.Math.PI / 180.0;
            return new UnityVector(-w.X * radPerDeg, -w.Z * radPerDeg, -w.Y * radPerDeg);
        }
        public static Quat Rotation(UnityRotation q) { return new Quat(-q.x, -q.z, -q.y, q.w); }
        public static UnityRotation Rotation(Quat q) { return new UnityRotation(-q.X, -q.Z, -q.Y, q.W); }
        public static Pose Pose(UnityVector position, UnityRotation rotation) { return new Pose(Position(position), Rotation(rotation)); }

        // Joint values (inspector units both sides): angles change sign, lengths (a prismatic joint's
        // slide, a point-on-line joint's, a cylindrical joint's second coordinate) do not. Which is
        // which is the library's joint table's to say (JointTypes).
        public static bool Slides(int jointType) { return JointTypes.ValueIsLength(jointType); }

        public static double JointValue(int jointType, double unityValue)
        {
            return Slides(jointType) ? unityValue : -unityValue;
        }

        public static double UnityJointValue(int jointType, double libraryValue)
        {
            return Slides(jointType) ? libraryValue : -libraryValue;
        }

        // Cylindrical (0 angle, 1 slide) and planar joints (0 x, 1 y, 2 angle) have several scalar
        // coordinates, each driven and limited on its own; other joints have one at most, their value.
        public static bool HasSeveralCoordinates(int jointType) { return JointTypes.HasSeveralScalarCoordinates(jointType); }
        public static int ValueCoordinate(int jointType) { return JointTypes.ValueCoordinate(jointType); }

        public static bool CoordinateSlides(int jointType, int coordinate) { return JointTypes.CoordinateIsLength(jointType, coordinate); }

        public static double CoordinateValue(int jointType, int coordinate, double unityValue)
        {
            return CoordinateSlides(jointType, coordinate) ? unityValue : -unityValue;
        }

        public static double UnityCoordinateValue(int jointType, int coordinate, double libraryValue)
        {
            return CoordinateSlides(jointType, coordinate) ? libraryValue : -libraryValue;
        }

        // A screw's lead: a turn's sign changes with the frame, the slide's does not, so the hand does.
        public static double Lead(double unityMillimetresPerTurn) { return -unityMillimetresPerTurn; }

        // value_b = ratio * value_a + offset in inspector units, into the library's: each value turns by
        // its own sign (JointValue), so the ratio by b's over a's and the offset by b's.
        public static void Coupling(int typeA, int typeB, double unityRatio, double unityOffset, out double ratio, out double offset)
        {
            double a = JointValue(typeA, 1.0), b = JointValue(typeB, 1.0);
            ratio = unityRatio * b / a;
            offset = unityOffset * b;
        }

        // What a joint's Driven, DriveValue, limits and current value act on (JointData.Coordinate; -1
        // its value) measures a length.
        public static bool DrivenCoordinateSlides(int jointType, int coordinate)
        {
            return coordinate < 0 ? Slides(jointType) : CoordinateSlides(jointType, coordinate);
        }

        // The inspector's unit system: 1 since lengths are millimetres. Components saved before it (0)
        // held their lengths in metres and are converted once when loaded (FromLegacyUnits).
        public const int InspectorUnitSystem = 1;
        public static float FromLegacyUnits(bool isLength, float value) { return isLength ? (float)(value * MillimetresPerMetre) : value; }

        // A coupling saved in metres: its ratio scales by B's length factor over A's, its offset by B's.
        public static void CouplingFromLegacyUnits(bool aSlides, bool bSlides, ref float ratio, ref float offset)
        {
            ratio = FromLegacyUnits(bSlides, ratio) / FromLegacyUnits(aSlides, 1f);
            offset = FromLegacyUnits(bSlides, offset);
        }

        // Limits keep lower <= upper after the sign change.
        public static void Limits(int jointType, double unityLower, double unityUpper, out double lower, out double upper)
        {
            CoordinateLimits(jointType, ValueCoordinate(jointType), unityLower, unityUpper, out lower, out upper);
        }

        public static void CoordinateLimits(int jointType, int coordinate, double unityLower, double unityUpper, out double lower, out double upper)
        {
            double a = CoordinateValue(jointType, coordinate, unityLower), b = CoordinateValue(jointType, coordinate, unityUpper);
            lower = a < b ? a : b;
            upper = a < b ? b : a;
        }
    }
}
