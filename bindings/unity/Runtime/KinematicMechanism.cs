// A closed-chain mechanism: its KinematicJoints (in children) and the links they join. Its own Transform
// is the fixed base. Every mechanism of a scene is solved in one call per FixedUpdate (KinematicScene).
using System.Collections.Generic;
using UnityEngine;
using UnityEngine.Events;

namespace KinematicJoints.Unity
{
    // Converged changed: true when a solve converges after one that did not (or the first), false when
    // one fails after one that converged (realvirtual's "Signal Converged").
    [System.Serializable]
    public class ConvergedEvent : UnityEvent<bool> { }

    [DisallowMultipleComponent]
    [AddComponentMenu("Kinematic Joints/Kinematic Mechanism")]
    public class KinematicMechanism : MonoBehaviour
    {
        [Header("Solver")]
        // The library's own defaults (kj_solver_settings_init), not a copy of them.
        public int solverIterations = SolverDefaults.Settings.MaxIterations;
        public double damping = SolverDefaults.Settings.Damping;
        [Tooltip("Largest constraint error accepted, mm")] public double tolerance = SolverDefaults.Settings.ToleranceMm;

        [Header("Motion")]
        [Tooltip("After each solve, every link's velocity for the drives' rates (the change of the active joints' values over the fixed time step): GetLinkVelocity reads it")]
        public bool computeVelocities = true;

        [Header("Events")]
        public ConvergedEvent onConvergedChanged = new ConvergedEvent();
        public event System.Action<bool> ConvergedChanged;

        [Header("Gizmos")]
        public bool drawGizmos = true;
        [Tooltip("A joint symbol's size, mm; 0: a tenth of the mechanism's size")] public float gizmoSymbolSize;
        // The joint whose Body A and Body B sides the gizmos colour (the joint inspector sets it).
        [System.NonSerialized] public int selectedJoint = -1;

        [Header("Status")]
        public bool converged;
        [Tooltip("Largest constraint error, mm")] public float residualError;
        [Tooltip("Milliseconds")] public float solveTime;
        public int iterations;
        [Tooltip("Why the last solve ended: converged, unreachable, singular, failed, budget spent")] public string termination = "no solve";

        // The native state after the last editor action (RecordEditorState), serialized with the
        // component so that Unity's Undo brings back the bytes with the Transforms: OnUndoRedo then
        // restores the mechanism exactly.
        [SerializeField, HideInInspector] public byte[] editorState;

        private BuiltMechanism built;
        private KinematicJoint[] joints = new KinematicJoint[0];
        private readonly List<Transform> links = new List<Transform>();
        private readonly List<KinematicTarget> targets = new List<KinematicTarget>();
        private UnityVector[] positions = new UnityVector[0];
        private UnityRotation[] rotations = new UnityRotation[0];
        private UnityVector[] linearVelocities = new UnityVector[0], angularVelocities = new UnityVector[0];
        private bool velocitiesKnown;
        private bool solvedOnce;  // ConvergedChanged fires on the first solve too
        private readonly GizmoLines gizmoLines = new GizmoLines();
        // Per link: its Rigidbody when kinematic, moved with MovePosition / MoveRotation so that the
        // physics step sees the motion (contacts, joints to dynamic bodies); null for a plain Transform.
        private Rigidbody[] kinematicBodies = new Rigidbody[0];
        // Resolved once per build: Object.name allocates a new string on every read, and FixedUpdate
        // must not produce garbage.
        private string[] jointKeys = new string[0];
        private readonly Dictionary<Transform, BodyId> linkIds = new Dictionary<Transform, BodyId>();
        // The moving links (indices into links) parents before children: a link written after its
        // parent stays where it is written, whatever nests under what.
        private int[] writeOrder = new int[0];
        // The base's world pose the mechanism was last given (Rebuild or PushInputs).
        private Vector3 basePosition;
        private Quaternion baseRotation;

        internal BuiltMechanism Built { get { return built; } }

        void OnEnable()
        {
            Rebuild();
            KinematicScene.Register(this);
        }

        void OnDisable()
        {
            KinematicScene.Unregister(this);
            if (built != null) built.Dispose();
            built = null;
        }

        // Reads the joints under this GameObject and builds the native mechanism from them.
        public void Rebuild()
        {
            // Let go of the old one first: a build that throws leaves no mechanism, never a disposed one.
            if (built != null) built.Dispose();
            built = null;
            // A mechanism nested under one of our links is its own (a gripper on a Delta's tool): its
            // joints are not ours.
            var own = new List<KinematicJoint>();
            foreach (KinematicJoint j in GetComponentsInChildren<KinematicJoint>())
            {
                if (OwnerOf(j.transform) == this) own.Add(j);
            }
            joints = own.ToArray();
            links.Clear();
            links.Add(transform);
            var bodies = new List<BodyData> { Body(transform, true) };
            var data = new List<JointData>();
            foreach (KinematicJoint j in joints)
            {
                if (j.bodyB == null)
                    throw new System.ArgumentException("joint '" + j.name + "' of mechanism '" + name +
                                                       "' has no Body B: a joint joins two bodies (an empty Body A is the world)");
                foreach (Transform link in new[] { j.bodyA, j.bodyB })
                {
                    if (link != null && !links.Contains(link))
                    {
                        links.Add(link);
                        bodies.Add(Body(link, false));
                    }
                }
                data.Add(j.ToData(j.bodyA == null ? null : NameOf(j.bodyA), NameOf(j.bodyB)));
            }
            RefuseNestedMechanismsOnOurLinks();
            foreach (Transform link in links) RefuseScale(link);
            var couplings = new List<CouplingData>();
            foreach (KinematicCoupling c in GetComponentsInChildren<KinematicCoupling>())
            {
                // The builder finds joints by name: a joint of another mechanism could share a name with one of ours.
                foreach (KinematicJoint j in new[] { c.jointA, c.jointB })
                {
                    if (j != null && System.Array.IndexOf(joints, j) < 0)
                        throw new System.ArgumentException("coupling '" + c.name + "' refers to joint '" + j.name +
                                                           "', which is not under mechanism '" + name + "'");
                }
                c.ConvertLegacyUnits();  // in edit mode no Awake ran
                couplings.Add(c.ToData());
            }
            built = MechanismBuilder.Build(bodies, data, couplings);
            jointKeys = new string[joints.Length];
            for (int i = 0; i < joints.Length; ++i) jointKeys[i] = joints[i].name;
            linkIds.Clear();
            foreach (Transform link in links) linkIds[link] = built.Bodies[NameOf(link)];
            SolverSettings s = built.Mechanism.Settings;
            s.MaxIterations = solverIterations;
            s.Damping = damping;
            s.ToleranceMm = tolerance;
            built.Mechanism.Settings = s;
            positions = new UnityVector[links.Count];
            rotations = new UnityRotation[links.Count];
            linearVelocities = new UnityVector[links.Count];
            angularVelocities = new UnityVector[links.Count];
            velocitiesKnown = false;
            kinematicBodies = new Rigidbody[links.Count];
            for (int i = 1; i < links.Count; ++i)
            {
                Rigidbody body = links[i].GetComponent<Rigidbody>();
                kinematicBodies[i] = body != null && body.isKinematic ? body : null;
            }
            writeOrder = ParentsFirst(links);
            basePosition = transform.position;
            baseRotation = transform.rotation;
        }

        // Anchors, axes and poses are taken in metres as they are: a scaled base or link would be solved
        // at the wrong size, so it is refused (scale the meshes under the links instead).
        private void RefuseScale(Transform link)
        {
            Vector3 s = link.lossyScale;
            const float off = 1e-6f;
            if (System.Math.Abs(s.x - 1) > off || System.Math.Abs(s.y - 1) > off || System.Math.Abs(s.z - 1) > off)
                throw new System.ArgumentException("'" + link.name + "' of mechanism '" + name + "' is scaled (" + s.x + ", " + s.y + ", " + s.z +
                                                   "): the solver takes links at scale 1; scale the meshes under the links instead");
        }

        // The mechanism a joint belongs to: the nearest one at or above it.
        private static KinematicMechanism OwnerOf(Transform t)
        {
            for (Transform up = t; up != null; up = up.parent)
            {
                KinematicMechanism m = up.GetComponent<KinematicMechanism>();
                if (m != null) return m;
            }
            return null;
        }

        // A nested mechanism rides on one of our links (its base), but may not move one of ours: two
        // mechanisms would write the same Transform.
        private void RefuseNestedMechanismsOnOurLinks()
        {
            foreach (KinematicJoint j in GetComponentsInChildren<KinematicJoint>())
            {
                KinematicMechanism owner = OwnerOf(j.transform);
                if (owner == this || owner == null) continue;
                foreach (Transform link in new[] { j.bodyA, j.bodyB })
                {
                    if (link != null && link != owner.transform && links.Contains(link))
                        throw new System.ArgumentException("mechanism '" + owner.name + "', nested in mechanism '" + name + "', moves '" + link.name +
                                                           "' (joint '" + j.name + "'), a link of '" + name +
                                                           "' too: a link belongs to one mechanism (a nested one may ride on it as its base)");
                }
            }
        }

        // Links 1 .. count-1 ordered by their depth in the scene's hierarchy (stable: equal depths keep
        // the order the joints name them in).
        private static int[] ParentsFirst(List<Transform> links)
        {
            var order = new List<int>();
            var depth = new int[links.Count];
            for (int i = 1; i < links.Count; ++i)
            {
                order.Add(i);
                for (Transform up = links[i].parent; up != null; up = up.parent) ++depth[i];
            }
            order.Sort((a, b) => depth[a] != depth[b] ? depth[a].CompareTo(depth[b]) : a.CompareTo(b));
            return order.ToArray();
        }

        // Edit mode has no OnEnable: every call that needs the native mechanism builds it first.
        private void EnsureBuilt()
        {
            if (built == null) Rebuild();
        }

        // The library's validation, for the inspector's panel.
        public ValidationReport Validate(out ValidationMessage[] messages)
        {
            EnsureBuilt();
            return built.Mechanism.Validate(out messages);
        }

        // The component a validation message names: its joint's KinematicJoint, or its body's Transform.
        public Object ComponentOf(int joint, int body)
        {
            if (joint >= 0 && joint < joints.Length) return joints[joint];
            if (body >= 0 && body < links.Count) return links[body];
            return null;
        }

        // This mechanism's index of a joint (the library's), -1 if it is not one of its own.
        public int JointIndexOf(KinematicJoint joint) { return System.Array.IndexOf(joints, joint); }

        // "Validate": the library's report, in the console.
        public void Validate()
        {
            ValidationMessage[] messages;
            ValidationReport r = Validate(out messages);
            Debug.Log(name + ": " + r.JointCount + " joints, " + r.LoopCount + " loops, Grubler " + r.GrublerDof + ", mobility " +
                      r.Mobility + ", undriven " + r.UndrivenDof);
            foreach (ValidationMessage m in messages)
            {
                if (m.Severity == MessageSeverity.Error)
                    Debug.LogError(name + ": " + m.Text);
                else
                    Debug.LogWarning(name + ": " + m.Text);
            }
        }

        // "Solve Now": one solve outside FixedUpdate (in edit mode too).
        public void SolveNow()
        {
            EnsureBuilt();
            PushInputs();
            Apply(built.Mechanism.Solve());
        }

        public int GetActiveJointCount()
        {
            EnsureBuilt();
            return built.Mechanism.ActiveJoints().Length;
        }

        // Inverse mode in Unity's coordinates: the active joints' values (degrees or mm, in the order
        // of the library's active joints) that bring localPoint (metres, link's frame) of `link` to
        // worldTarget (metres, world); nothing moves. True when reachable.
        public bool SolveInverse(Transform link, Vector3 localPoint, Vector3 worldTarget, double[] values)
        {
            EnsureBuilt();
            PushInputs();
            return built.SolveInverse(NameOf(link), Frames.From(localPoint), Frames.From(worldTarget), values);
        }

        // The same, with the drives set to those values and the links moved there.
        public bool DriveToPosition(Transform link, Vector3 localPoint, Vector3 worldTarget)
        {
            EnsureBuilt();
            PushInputs();
            bool reachable = built.DriveToPosition(NameOf(link), Frames.From(localPoint), Frames.From(worldTarget));
            Apply(built.Mechanism.LastReport);
            KeepDrivesWhereTheSolvePutThem();
            return reachable;
        }

        // The whole native state (poses, drives, turns, the motion history), for an editor's Undo or a
        // rewind: RestoreState puts it back, and every later solve is as if it had never left.
        public byte[] SaveState()
        {
            EnsureBuilt();
            return built.Mechanism.SaveState();
        }

        public void RestoreState(byte[] snapshot)
        {
            EnsureBuilt();
            built.Mechanism.RestoreState(snapshot);
            Apply(built.Mechanism.LastReport);
            KeepDrivesWhereTheSolvePutThem();
        }

        // After an editor action: the state Undo will bring back with this component.
        public void RecordEditorState() { editorState = SaveState(); }

        // Unity's Undo or Redo put the serialized fields back: the native state follows them.
        public void OnUndoRedo()
        {
            if (editorState != null && editorState.Length > 0) RestoreState(editorState);
        }

        void OnDrawGizmos()
        {
            if (!drawGizmos || built == null) return;
            gizmoLines.Update(built.Mechanism, selectedJoint, gizmoSymbolSize);
            for (int i = 0; i < gizmoLines.Count; ++i)
            {
                GizmoLine line = gizmoLines.Lines[i];
                Gizmos.color = GizmoColours.Of(line.Colour);
                Vector3 from = Frames.To(line.From), to = Frames.To(line.To);
                if (!line.Dashed)
                {
                    Gizmos.DrawLine(from, to);
                    continue;
                }
                const int dashes = 8;
                Vector3 piece = new Vector3((to.x - from.x) / (2 * dashes), (to.y - from.y) / (2 * dashes), (to.z - from.z) / (2 * dashes));
                for (int k = 0; k < dashes; ++k)
                {
                    Vector3 start = new Vector3(from.x + 2 * k * piece.x, from.y + 2 * k * piece.y, from.z + 2 * k * piece.z);
                    Gizmos.DrawLine(start, start + piece);
                }
            }
        }

        internal void AddTarget(KinematicTarget t) { if (!targets.Contains(t)) targets.Add(t); }
        internal void RemoveTarget(KinematicTarget t)
        {
            targets.Remove(t);
            if (built != null && t.targetLink != null) built.Mechanism.ClearTarget(LinkId(t.targetLink));
        }

        internal void PushInputs()
        {
            if (built == null) return;
            PushBasePose();
            for (int i = 0; i < joints.Length; ++i)
            {
                KinematicJoint j = joints[i];
                if (!j.drivenBy) continue;
                if (!j.ramp.Started) j.ramp.Reset(j.driveSpeed > 0 && solvedOnce ? j.currentValue : j.driveValue);
                built.SetDrive(jointKeys[i], j.ramp.Step(j.driveValue, j.driveSpeed, j.driveAcceleration, Time.fixedDeltaTime));
            }
            foreach (KinematicTarget t in targets)
            {
                BodyId link = LinkId(t.targetLink);
                if (t.trackingActive)
                {
                    built.Mechanism.SetTarget(link, UnityFrames.InspectorPoint(Frames.From(t.localPoint)), UnityFrames.Position(Frames.From(t.transform.position)));
                }
                else
                {
                    built.Mechanism.ClearTarget(link);
                }
            }
        }

        // The base moved (the GameObject was moved or turned, or an object it hangs under moved): the
        // library carries the whole mechanism with its fixed frame, so the links follow it rigidly
        // before the solve starts. World coordinates; the Transform's scale is not applied.
        private void PushBasePose()
        {
            Vector3 p = transform.position;
            Quaternion q = transform.rotation;
            if (p.x == basePosition.x && p.y == basePosition.y && p.z == basePosition.z && q.x == baseRotation.x && q.y == baseRotation.y &&
                q.z == baseRotation.z && q.w == baseRotation.w)
                return;
            built.Mechanism.SetPose(linkIds[transform], UnityFrames.Pose(Frames.From(p), Frames.From(q)));
            basePosition = p;
            baseRotation = q;
        }

        internal void Apply(SolveReport report)
        {
            bool changed = report.IsConverged != converged || !solvedOnce;
            solvedOnce = true;
            converged = report.IsConverged;
            iterations = report.Iterations;
            termination = Mechanism.TerminationName(report.Termination);
            residualError = (float)report.ResidualMm;
            solveTime = (float)report.SolveTimeMs;
            built.ReadPoses(positions, rotations);
            foreach (int i in writeOrder)  // the base (index 0) is not moved by the solver
            {
                Vector3 p = Frames.To(positions[i]);
                Quaternion q = Frames.To(rotations[i]);
                if (kinematicBodies[i] != null)
                {
                    kinematicBodies[i].MovePosition(p);
                    kinematicBodies[i].MoveRotation(q);
                }
                else
                {
                    links[i].SetPositionAndRotation(p, q);
                }
            }
            velocitiesKnown = computeVelocities && built.SolveVelocities(Time.fixedDeltaTime, linearVelocities, angularVelocities);
            for (int i = 0; i < joints.Length; ++i) joints[i].currentValue = (float)built.JointValue(jointKeys[i]);
            bool tracked = false;
            foreach (KinematicTarget t in targets)
            {
                t.reachable = report.IsReachable;
                t.remainingDistance = (float)report.TargetDistanceMm;
                tracked |= t.trackingActive;
            }
            // Tracking moved the drives: they stay there when tracking is switched off.
            if (tracked) KeepDrivesWhereTheSolvePutThem();
            if (changed)
            {
                if (ConvergedChanged != null) ConvergedChanged(converged);
                if (onConvergedChanged != null) onConvergedChanged.Invoke(converged);
            }
        }

        private void KeepDrivesWhereTheSolvePutThem()
        {
            for (int i = 0; i < joints.Length; ++i)
            {
                if (!joints[i].drivenBy) continue;
                joints[i].driveValue = joints[i].currentValue;
                joints[i].ramp.Reset(joints[i].currentValue);
            }
        }

        // A link's velocity after the last solve (world frame: its origin's in m/s, its angular velocity
        // in rad/s, as Rigidbody's); false for a Transform that is not a link of this mechanism, or
        // when none is known (computeVelocities off, no solve yet, a chain left open).
        public bool GetLinkVelocity(Transform link, out Vector3 linear, out Vector3 angular)
        {
            linear = Vector3.zero;
            angular = Vector3.zero;
            int i = velocitiesKnown ? links.IndexOf(link) : -1;
            if (i < 0) return false;
            linear = Frames.To(linearVelocities[i]);
            angular = Frames.To(angularVelocities[i]);
            return true;
        }

        private BodyId LinkId(Transform link)
        {
            BodyId id;
            if (!linkIds.TryGetValue(link, out id))
            {
                id = built.Bodies[NameOf(link)];  // a target link no joint names: resolved once
                linkIds[link] = id;
            }
            return id;
        }

        private static BodyData Body(Transform t, bool isFixed)
        {
            return new BodyData { Name = NameOf(t), Position = Frames.From(t.position), Rotation = Frames.From(t.rotation), IsFixed = isFixed };
        }

        // Transforms may share names: the instance id keeps body names unique.
        private static string NameOf(Transform t) { return t.name + "#" + t.GetInstanceID(); }
    }
}
