// Builds a library mechanism from the data Unity components hold (KinematicMechanism, KinematicJoint),
// in Unity's units and frame, and reads it back the same way. No Unity types: Mono tests cover it.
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
        public UnityVector AnchorA, AnchorB;         // in each body's local frame, metres
        public UnityVector AxisA = new UnityVector(0, 0, 1), AxisB;
        public bool UseLimits;
        public double LowerLimit, UpperLimit;        // degrees (revolute) or metres (prismatic), Unity's sense
        public bool Driven;                          // realvirtual's "Driven By": an active joint
        public double DriveValue;                    // degrees or metres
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

        internal void AddJointType(string name, int type) { jointTypes[name] = type; }

        public void SetDrive(string joint, double unityValue)
        {
            Mechanism.SetDrive(Joints[joint], UnityFrames.JointValue(jointTypes[joint], unityValue));
        }

        public double JointValue(string joint)
        {
            return UnityFrames.UnityJointValue(jointTypes[joint], Mechanism.GetValue(Joints[joint]));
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

        public void Dispose() { Mechanism.Dispose(); }
    }

    public static class MechanismBuilder
    {
        public static BuiltMechanism Build(IList<BodyData> bodies, IList<JointData> joints)
        {
            if (bodies == null || joints == null) throw new ArgumentNullException(bodies == null ? "bodies" : "joints");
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
                    def.AnchorA = UnityFrames.Position(j.AnchorA);
                    def.AnchorB = UnityFrames.Position(j.AnchorB);
                    def.AxisA = UnityFrames.Direction(j.AxisA);
                    def.AxisB = UnityFrames.Direction(j.AxisB);
                    if (j.UseLimits)
                    {
                        def.UseLimits = 1;
                        UnityFrames.Limits(j.Type, j.LowerLimit, j.UpperLimit, out def.LowerLimit, out def.UpperLimit);
                    }
                    built.Joints[j.Name] = mechanism.AddJoint(j.Name, def);
                    built.AddJointType(j.Name, j.Type);
                    if (j.Driven) built.SetDrive(j.Name, j.DriveValue);
                }
            }
            catch
            {
                built.Dispose();
                throw;
            }
            return built;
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
