// A joint between two links (Transforms), named and laid out as in realvirtual's Kinematic Joints.
// Anchors and axes are in each link's local frame (Unity's axes); every length in the inspector is in
// millimetres and every angle in degrees (UnityFrames states the units and converts them).
using UnityEngine;

namespace KinematicJoints.Unity
{
    public enum KinematicJointType
    {
        Revolute = 0, Prismatic = 1, Spherical = 2, Universal = 3, Cylindrical = 4, Planar = 5, Screw = 6, PointOnLine = 7,
        PointInPlane = 8, Distance = 9
    }

    [AddComponentMenu("Kinematic Joints/Kinematic Joint")]
    public class KinematicJoint : InspectorUnitsBehaviour
    {
        public KinematicJointType type = KinematicJointType.Revolute;
        [Tooltip("Empty: the world")] public Transform bodyA;
        public Transform bodyB;
        [Tooltip("mm, in each link's frame")] public Vector3 anchorA, anchorB;
        public Vector3 axisA = Vector3.forward;
        [Tooltip("Universal: the secondary axis on body B. Revolute/prismatic: leave zero")] public Vector3 axisB;
        public bool useLimits;
        [Tooltip("Degrees, or mm for a sliding coordinate")] public float lowerLimit, upperLimit;
        [Tooltip("Driven By: an active joint whose value is set from Drive Value")] public bool drivenBy;
        [Tooltip("Degrees, or mm for a sliding coordinate")] public float driveValue;
        [Tooltip("Deg/s or mm/s the drive moves to its value at; 0: it jumps there")] public float driveSpeed;
        [Tooltip("Deg/s² or mm/s² it speeds up and slows down at; 0: no ramp")] public float driveAcceleration;
        internal DriveRamp ramp;
        [Tooltip("Read back after every solve: degrees or mm")] public float currentValue;
        [Tooltip("Screw: mm of slide per turn, signed")] public float lead;
        [Tooltip("Distance: the rod's length in mm; 0 takes it from the placed links")] public float distance;
        [Tooltip("Cylindrical: 0 angle, 1 slide; planar: 0 x, 1 y, 2 angle; -1: the joint's value. Drive, limits and Current Value act on it")]
        public int coordinate = -1;

        // Whether Drive Value, the limits and Current Value are millimetres (else degrees), and the label.
        public bool DrivenCoordinateSlides { get { return UnityFrames.DrivenCoordinateSlides((int)type, coordinate); } }
        public string DrivenUnit { get { return DrivenCoordinateSlides ? "mm" : "deg"; } }

        protected override void LengthsFromMetres()
        {
            bool slides = DrivenCoordinateSlides;
            anchorA = anchorA * (float)UnityFrames.MillimetresPerMetre;
            anchorB = anchorB * (float)UnityFrames.MillimetresPerMetre;
            lead = UnityFrames.FromLegacyUnits(true, lead);
            distance = UnityFrames.FromLegacyUnits(true, distance);
            lowerLimit = UnityFrames.FromLegacyUnits(slides, lowerLimit);
            upperLimit = UnityFrames.FromLegacyUnits(slides, upperLimit);
            driveValue = UnityFrames.FromLegacyUnits(slides, driveValue);
            driveSpeed = UnityFrames.FromLegacyUnits(slides, driveSpeed);
            driveAcceleration = UnityFrames.FromLegacyUnits(slides, driveAcceleration);
            currentValue = UnityFrames.FromLegacyUnits(slides, currentValue);
        }

        // The plain data the builder reads (see MechanismBuilder, covered by the Mono tests).
        public JointData ToData(string bodyAName, string bodyBName)
        {
            return new JointData
            {
                Name = name, Type = (int)type, BodyA = bodyAName, BodyB = bodyBName,
                AnchorA = Frames.From(anchorA), AnchorB = Frames.From(anchorB), AxisA = Frames.From(axisA), AxisB = Frames.From(axisB),
                UseLimits = useLimits, LowerLimit = lowerLimit, UpperLimit = upperLimit, Driven = drivenBy, DriveValue = driveValue,
                Lead = lead, Distance = distance, Coordinate = coordinate,
            };
        }
    }

    // UnityEngine types to and from the plain structs the builder takes.
    internal static class Frames
    {
        public static UnityVector From(Vector3 v) { return new UnityVector(v.x, v.y, v.z); }
        public static UnityRotation From(Quaternion q) { return new UnityRotation(q.x, q.y, q.z, q.w); }
        public static Vector3 To(UnityVector v) { return new Vector3((float)v.x, (float)v.y, (float)v.z); }
        public static Quaternion To(UnityRotation q) { return new Quaternion((float)q.x, (float)q.y, (float)q.z, (float)q.w); }
    }
}
