// Builds a library mechanism from the data Unity components hold (KinematicMechanism, KinematicJoint),
// in Unity's frame and the units UnityFrames states (scene positions in metres, every joint quantity
// in millimetres and degrees), and reads it back the same way. No Unity types: Mono tests cover it.
using System;
using System.Collections.Generic;

namespace KinematicJoints.Unity
{
    public class BodyData
    {
        public string Name;
        public UnityVector Position;                 // world, metres
        public UnityRotation Rotation = UnityRotation.Identity;
        public bool IsFixed;
    }

    public class JointData
    {
        public string Name;
        public int Type = JointType.Revolute;
        public string BodyA;                         // null or empty: the world
        public string BodyB;
        public UnityVector AnchorA, AnchorB;         // in each body's local frame, millimetres
        public UnityVector AxisA = new UnityVector(0, 0, 1), AxisB;
        public bool UseLimits;
        public double LowerLimit, UpperLimit;        // degrees (revolute) or millimetres (prismatic), Unity's sense
        public bool Driven;                          // realvirtual's "Driven By": an active joint
        public double DriveValue;                    // degrees or millimetres
        public double Lead;                          // screw: millimetres per turn, Unity's sense of turn
        public double Distance;                      // distance joint: the rod's length, millimetres; 0: as placed
        public int Coordinate = -1;                  // what Driven, DriveValue and the limits act on: cylindrical 0 angle,
                                                     // 1 slide; planar 0 x, 1 y, 2 angle; -1 the joint's value
    }

    // value_b = Ratio * value_a + Offset in inspector units (degrees, millimetres), Unity's sense of turn.
    // Gear: turns of B per turn of A; rack and pinion: millimetres of rack per turn of pinion A.
    public class CouplingData
    {
        public string Name;
        public int Type = CouplingType.Linear;
        public string JointA, JointB;
        public double Ratio = 1, Offset;
    }

    public sealed class BuiltMechanism : IDisposable
    {
        public readonly Mechanism Mechanism;
        public readonly Dictionary<string, BodyId> Bodies = new Dictionary<string, BodyId>();
        public readonly Dictionary<string, JointId> Joints = new Dictionary<string, JointId>();
        private readonly Dictionary<string, int> jointTypes = new Dictionary<string, int>();
        private readonly Pose[] poseBuffer;

        internal BuiltMechanism(Mechanism mechanism, int bodyCount)
        {
            Mechanism = mechanism;
            poseBuffer = new Pose[bodyCount];
        }

        private readonly Dictionary<string, int> jointCoordinates = new Dictionary<string, int>();

        internal void AddJointType(string name, int type, int coordinate)
        {
            jointTypes[name] = type;
            jointCoordinates[name] = coordinate;
        }
        internal int JointType(string name) { return jointTypes[name]; }

        // The drive of the joint's coordinate (JointData.Coordinate), in degrees or millimetres.
        public void SetDrive(string joint, double unityValue)
        {
            int type = jointTypes[joint], c = jointCoordinates[joint];
            if (UnityFrames.HasSeveralCoordinates(type))
                Mechanism.SetCoordinateDrive(Joints[joint], c, UnityFrames.CoordinateValue(type, c, unityValue));
            else
                Mechanism.SetDrive(Joints[joint], UnityFrames.JointValue(type, unityValue));
        }

        // The value of the joint's coordinate (JointData.Coordinate), in degrees or millimetres.
        public double JointValue(string joint)
        {
            int type = jointTypes[joint], c = jointCoordinates[joint];
            if (UnityFrames.HasSeveralCoordinates(type))
                return UnityFrames.UnityCoordinateValue(type, c, Mechanism.GetCoordinateState(Joints[joint], c).Value);
            return UnityFrames.UnityJointValue(type, Mechanism.GetValue(Joints[joint]));
        }

        // Inverse mode in Unity's frame: the active coordinates' values (degrees or millimetres, in
        // Mechanism.ActiveJoints order) that bring localPoint (metres, the link's frame) of `link` to
        // worldTarget (metres); the mechanism is left as it was. True when reachable.
        public bool SolveInverse(string link, UnityVector localPoint, UnityVector worldTarget, double[] unityValues)
        {
            int[] joints = Mechanism.ActiveJoints(), coordinates = Mechanism.ActiveCoordinates();
            var values = new double[joints.Length];
            bool reachable = Mechanism.SolveInverse(Bodies[link], UnityFrames.Position(localPoint), UnityFrames.Position(worldTarget), values);
            for (int k = 0; k < joints.Length && k < unityValues.Length; ++k)
                unityValues[k] = UnityFrames.UnityCoordinateValue(Mechanism.GetState(new JointId(joints[k])).Type, coordinates[k], values[k]);
            return reachable;
        }

        // The same solve, its values written into the drives and the mechanism moved there.
        public bool DriveToPosition(string link, UnityVector localPoint, UnityVector worldTarget)
        {
            return Mechanism.DriveToPosition(Bodies[link], UnityFrames.Position(localPoint), UnityFrames.Position(worldTarget));
        }

        // All body poses in Unity's frame, in one library call per frame.
        public void ReadPoses(UnityVector[] positions, UnityRotation[] rotations)
        {
            int count = Mechanism.GetBodyPoses(poseBuffer);
            for (int i = 0; i < count && i < positions.Length; ++i)
            {
                positions[i] = UnityFrames.Position(poseBuffer[i].Position);
                rotations[i] = UnityFrames.Rotation(poseBuffer[i].Rotation);
            }
        }

        // The active coordinates (joint, coordinate), their values at the last SolveVelocities and
        // their rates: read once per build, then reused, so that a frame allocates nothing.
        private int[] activeJoints, activeCoordinates;
        private double[] activeValues, activeRates;
        private bool haveValues;
        private Twist[] twistBuffer;

        // The velocities of the solved pose in Unity's frame (m/s, rad/s), for the active coordinates'
        // rates over the last `seconds`: the change of their values since the last call (the drives'
        // and, in inverse mode, the targets' doing alike; zero the first time). False (and the
        // velocities left as they were) where the library gives none: a chain the solve left open.
        public bool SolveVelocities(double seconds, UnityVector[] linear, UnityVector[] angular)
        {
            if (activeJoints == null)
            {
                activeJoints = Mechanism.ActiveJoints();
                activeCoordinates = Mechanism.ActiveCoordinates();
                activeValues = new double[activeJoints.Length];
                activeRates = new double[activeJoints.Length];
                twistBuffer = new Twist[poseBuffer.Length];
            }
            for (int k = 0; k < activeJoints.Length; ++k)
            {
                double value = Mechanism.GetCoordinateState(new JointId(activeJoints[k]), activeCoordinates[k]).Value;
                activeRates[k] = haveValues && seconds > 0 ? (value - activeValues[k]) / seconds : 0.0;
                activeValues[k] = value;
            }
            haveValues = true;
            try
            {
                Mechanism.SolveVelocities(activeRates);
            }
            catch (KjException)
            {
                return false;
            }
            int count = Mechanism.GetVelocities(twistBuffer);
            for (int i = 0; i < count && i < linear.Length; ++i)
            {
                linear[i] = UnityFrames.Velocity(twistBuffer[i].Linear);
                angular[i] = UnityFrames.AngularVelocity(twistBuffer[i].Angular);
            }
            return true;
        }

        public void Dispose() { Mechanism.Dispose(); }
    }

    public static class MechanismBuilder
    {
        public static BuiltMechanism Build(IList<BodyData> bodies, IList<JointData> joints) { return Build(bodies, joints, new CouplingData[0]); }

        public static BuiltMechanism Build(IList<BodyData> bodies, IList<JointData> joints, IList<CouplingData> couplings)
        {
            if (bodies == null || joints == null || couplings == null)
                throw new ArgumentNullException(bodies == null ? "bodies" : joints == null ? "joints" : "couplings");
            Mechanism mechanism = new Mechanism();
            BuiltMechanism built = new BuiltMechanism(mechanism, bodies.Count);
            try
            {
                foreach (BodyData b in bodies)
                {
                    built.Bodies[b.Name] = mechanism.AddBody(b.Name, UnityFrames.Pose(b.Position, b.Rotation), b.IsFixed);
                }
                foreach (JointData j in joints)
                {
                    JointDef def = Mechanism.JointDefaults();
                    def.Type = j.Type;
                    def.BodyA = string.IsNullOrEmpty(j.BodyA) ? Native.World : Lookup(built.Bodies, j.BodyA, j.Name).Index;
                    def.BodyB = Lookup(built.Bodies, j.BodyB, j.Name).Index;
                    def.AnchorA = UnityFrames.InspectorPoint(j.AnchorA);
                    def.AnchorB = UnityFrames.InspectorPoint(j.AnchorB);
                    def.AxisA = UnityFrames.Direction(j.AxisA);
                    def.AxisB = UnityFrames.Direction(j.AxisB);
                    bool several = UnityFrames.HasSeveralCoordinates(j.Type);
                    if (j.Coordinate > 0 && !several)
                        throw new ArgumentException("joint '" + j.Name + "' has one coordinate, its value; Coordinate " + j.Coordinate + " is for cylindrical and planar joints");
                    int coordinate = j.Coordinate < 0 ? UnityFrames.ValueCoordinate(j.Type) : j.Coordinate;
                    if (j.UseLimits && !several)
                    {
                        def.UseLimits = 1;
                        UnityFrames.Limits(j.Type, j.LowerLimit, j.UpperLimit, out def.LowerLimit, out def.UpperLimit);
                    }
                    def.Lead = UnityFrames.Lead(j.Lead);
                    def.Distance = j.Distance;
                    JointId added = mechanism.AddJoint(j.Name, def);
                    built.Joints[j.Name] = added;
                    built.AddJointType(j.Name, j.Type, coordinate);
                    if (j.UseLimits && several)
                    {
                        double lower, upper;
                        UnityFrames.CoordinateLimits(j.Type, coordinate, j.LowerLimit, j.UpperLimit, out lower, out upper);
                        mechanism.SetCoordinateLimits(added, coordinate, true, lower, upper);
                    }
                    if (j.Driven) built.SetDrive(j.Name, j.DriveValue);
                }
                foreach (CouplingData c in couplings)
                {
                    JointId a = LookupJoint(built, c.JointA, c.Name), b = LookupJoint(built, c.JointB, c.Name);
                    double ratio, offset;
                    UnityFrames.Coupling(built.JointType(c.JointA), built.JointType(c.JointB), c.Ratio, c.Offset, out ratio, out offset);
                    mechanism.AddCoupling(c.Name, c.Type, a, b, ratio, offset);
                }
            }
            catch
            {
                built.Dispose();
                throw;
            }
            return built;
        }

        private static JointId LookupJoint(BuiltMechanism built, string name, string coupling)
        {
            JointId id;
            if (name == null) throw new ArgumentException("coupling '" + coupling + "' is missing one of its two joints");
            if (!built.Joints.TryGetValue(name, out id))
            {
                throw new ArgumentException("coupling '" + coupling + "' refers to joint '" + name + "', which is not in the mechanism");
            }
            return id;
        }

        private static BodyId Lookup(Dictionary<string, BodyId> bodies, string name, string joint)
        {
            BodyId id;
            if (name == null || !bodies.TryGetValue(name, out id))
            {
                throw new ArgumentException("joint '" + joint + "' refers to body '" + name + "', which is not in the mechanism");
            }
            return id;
        }
    }

    // Every mechanism of a scene, solved once per FixedUpdate in one kj_solve_batch.
    public static class SceneSolver
    {
        private static readonly List<Mechanism> mechanisms = new List<Mechanism>();
        private static ulong[] ids = new ulong[0];
        private static SolveReport[] scratch = new SolveReport[0];

        public static void SolveAll(IList<BuiltMechanism> built, SolveReport[] reports, int threads = 0)
        {
            mechanisms.Clear();
            for (int i = 0; i < built.Count; ++i) mechanisms.Add(built[i].Mechanism);
            if (ids.Length < built.Count) ids = new ulong[built.Count];
            if (scratch.Length < built.Count) scratch = new SolveReport[built.Count];
            Mechanism.SolveBatch(mechanisms, ids, threads, scratch);
            if (reports != null) Array.Copy(scratch, reports, Math.Min(reports.Length, built.Count));
        }
    }
}
