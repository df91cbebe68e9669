// The Unity components' plain logic under Mono, against the real library, with the UnityEngine stub
// (bindings/unity/Tests~). Prints "N passed, N failed".
using System;
using static Checks;
using System.Collections.Generic;
using KinematicJoints;
using KinematicJoints.Unity;
using KinematicJoints.Unity.Samples;
using UnityEngine;

static class UnityRuntimeTests
{


    static int Main()
    {
        Run("a mechanism's solver defaults are the library's", DefaultsAreTheLibrarys);
        Run("a rebuild that throws leaves no disposed mechanism in place", ARebuildThatThrowsLeavesNoMechanismBehind);
        Run("a mechanism moved and turned between steps solves as one that never moved, relative to its base", AMovedMechanismCarriesItsLinks);
        Run("a DeltaRobot with its links nested three deep ends where the flat one does", ANestedDeltaEndsWhereTheFlatOneDoes);
        Run("a gripper on a Delta's tool follows the tool", AGripperOnADeltaFollowsItsTool);
        Run("a driven gripper's links move at the closed form's velocities; a kinematic Rigidbody link is moved by MovePosition", GripperLinkVelocities);
        Run("Solve Now works before any OnEnable (edit mode) and the converged signal fires on each change", SolveNowInEditModeAndTheConvergedSignal);
        Run("an undo through SaveState and RestoreState continues as a gripper that never moved", UndoThroughTheSnapshotContinuesAsATwin);
        Run("Unity's Undo of a jog, as EditorActions records it, continues as a gripper never jogged", UnityUndoOfAJogIsExact);
        Run("a drive ramp follows the trapezoid's and the triangle's closed forms; a gripper's plunger moves at its drive speed", DriveRampsFollowTheirClosedForms);
        Run("a joint without Body B and a nested mechanism moving the parent's links are refused by name", ConfigurationErrorsNameTheObjects);
        Run("a gripper's inverse and DriveToPosition in Unity's coordinates; tracking switched off keeps the drives", GripperInverseInUnityCoordinates);
        Run("a gripper saved in metres loads in millimetres and solves as one built in millimetres", AGripperSavedInMetresLoadsInMillimetres);
        return Report();
    }

    static void DefaultsAreTheLibrarys()
    {
        KinematicMechanism m = new GameObject("mechanism").AddComponent<KinematicMechanism>();
        using (Mechanism library = new Mechanism())
        {
            SolverSettings s = library.Settings;
            Check(m.damping == s.Damping, "damping " + m.damping + ", the library's " + s.Damping);
            Check(m.solverIterations == s.MaxIterations, "iterations " + m.solverIterations + ", the library's " + s.MaxIterations);
            Check(m.tolerance == s.ToleranceMm, "tolerance " + m.tolerance + ", the library's " + s.ToleranceMm);
        }
    }

    static void ARebuildThatThrowsLeavesNoMechanismBehind()
    {
        GameObject root = new GameObject("mechanism");
        KinematicMechanism m = root.AddComponent<KinematicMechanism>();
        GameObject crank = new GameObject("crank");
        crank.transform.SetParent(root.transform);
        GameObject pivotObject = new GameObject("pivot");
        pivotObject.transform.SetParent(root.transform);
        KinematicJoint pivot = pivotObject.AddComponent<KinematicJoint>();
        pivot.bodyB = crank.transform;
        m.Rebuild();
        Check(m.Built != null, "built");
        // A coupling to a joint of no mechanism of ours: the builder refuses it.
        KinematicJoint stranger = new GameObject("stranger").AddComponent<KinematicJoint>();
        GameObject couplingObject = new GameObject("coupling");
        couplingObject.transform.SetParent(root.transform);
        KinematicCoupling coupling = couplingObject.AddComponent<KinematicCoupling>();
        coupling.jointA = pivot;
        coupling.jointB = stranger;
        try
        {
            m.Rebuild();
            Check(false, "a coupling to another mechanism's joint raises");
        }
        catch (ArgumentException e) { Check(e.Message.Contains("not under mechanism"), e.Message); }
        Check(m.Built == null, "the disposed mechanism is not left in place");
    }

    // ---- scenes built from components, in the library's frame (mm) and converted to Unity's
    static Vector3 At(double x, double y, double z) { return Frames.To(UnityFrames.Position(new Vec3(x, y, z))); }
    static Vector3 Mm(double x, double y, double z) { return Frames.To(UnityFrames.InspectorPoint(new Vec3(x, y, z))); }  // an anchor
    static Vector3 Along(Vec3 direction) { return Frames.To(UnityFrames.Direction(direction)); }

    static Transform Link(string name, Transform parent, Vector3 world)
    {
        GameObject link = new GameObject(name);
        link.transform.SetParent(parent);
        link.transform.position = world;
        return link.transform;
    }

    static int jointCount;

    static KinematicJoint Joint(Transform root, KinematicJointType type, Transform a, Transform b, Vector3 anchorA, Vector3 anchorB, Vector3 axisA,
                                Vector3 axisB = new Vector3())
    {
        GameObject holder = new GameObject("joint_" + ++jointCount);  // the builder finds joints by name
        holder.transform.SetParent(root);
        KinematicJoint j = holder.AddComponent<KinematicJoint>();
        j.type = type;
        j.bodyA = a;
        j.bodyB = b;
        j.anchorA = anchorA;
        j.anchorB = anchorB;
        j.axisA = axisA;
        j.axisB = axisB;
        return j;
    }

    class Gripper
    {
        public KinematicMechanism Mechanism;
        public KinematicJoint Plunger;
        public Transform[] Links;
    }

    // The reference gripper: a plunger on a driven slide along z at (0, 0, 30), two links of 50 to
    // jaws at (-40, 0, 0) and (40, 0, 0) that slide along x on the base. Links nest under the base.
    static Gripper BuildGripper(string name, Transform parent, bool build = true)
    {
        GameObject root = new GameObject(name);
        if (parent != null) root.transform.SetParent(parent);
        root.transform.localPosition = Vector3.zero;
        root.transform.localRotation = Quaternion.identity;
        Gripper g = new Gripper { Mechanism = root.AddComponent<KinematicMechanism>() };
        Transform b = root.transform;
        Vector3 baseAt = b.position;
        Quaternion baseTurn = b.rotation;
        Func<double, double, double, Vector3> world = (px, py, pz) => baseAt + baseTurn * At(px, py, pz);
        Transform plunger = Link("plunger", b, world(0, 0, 30));
        Transform left = Link("link_l", b, world(0, 0, 30)), right = Link("link_r", b, world(0, 0, 30));
        Transform jawL = Link("jaw_l", b, world(-40, 0, 0)), jawR = Link("jaw_r", b, world(40, 0, 0));
        foreach (Transform t in new[] { plunger, left, right, jawL, jawR }) t.rotation = baseTurn;
        Vector3 zero = Vector3.zero, y = Along(new Vec3(0, 1, 0));
        g.Plunger = Joint(b, KinematicJointType.Prismatic, b, plunger, Mm(0, 0, 30), zero, Along(new Vec3(0, 0, 1)));
        g.Plunger.drivenBy = true;
        g.Plunger.driveValue = 0f;  // mm from the assembled height
        Joint(b, KinematicJointType.Revolute, plunger, left, zero, zero, y);
        Joint(b, KinematicJointType.Revolute, plunger, right, zero, zero, y);
        Joint(b, KinematicJointType.Revolute, left, jawL, Mm(-40, 0, -30), zero, y);
        Joint(b, KinematicJointType.Revolute, right, jawR, Mm(40, 0, -30), zero, y);
        Joint(b, KinematicJointType.Prismatic, b, jawL, Mm(-40, 0, 0), zero, Along(new Vec3(1, 0, 0)));
        Joint(b, KinematicJointType.Prismatic, b, jawR, Mm(40, 0, 0), zero, Along(new Vec3(1, 0, 0)));
        g.Links = new[] { plunger, left, right, jawL, jawR };
        if (build) g.Mechanism.Rebuild();
        return g;
    }

    // The plunger driven down at a constant 10 mm/s: the plunger moves at it, and each jaw at the
    // closed form's x' = -z z' / sqrt(l^2 - z^2) (z the plunger's height above the jaws, l the link's
    // 50 mm), in Unity's frame (m/s, x the library's x). The right jaw carries a kinematic Rigidbody,
    // which the mechanism moves with MovePosition and MoveRotation instead of its Transform.
    static void GripperLinkVelocities()
    {
        Gripper g = BuildGripper("velocity_gripper", null);
        Transform jawR = g.Links[4];
        Rigidbody body = jawR.gameObject.AddComponent<Rigidbody>();
        body.isKinematic = true;
        g.Mechanism.Rebuild();
        const double rate = -0.010;  // m/s
        Vector3 linear, angular;
        Check(!g.Mechanism.GetLinkVelocity(jawR, out linear, out angular), "no velocity before a solve");
        for (int k = 0; k <= 10; ++k)
        {
            g.Plunger.driveValue = (float)(UnityFrames.InspectorLength(rate) * Time.fixedDeltaTime * k);
            g.Mechanism.SolveNow();
            Check(g.Mechanism.converged, "converged at step " + k);
            if (k == 0) continue;  // the first solve has no earlier value to take a rate from
            double z = 30.0 + 1000.0 * rate * Time.fixedDeltaTime * k;  // mm above the jaws
            double expected = -z * (1000.0 * rate) / Math.Sqrt(50.0 * 50.0 - z * z) / 1000.0;  // m/s
            Check(g.Mechanism.GetLinkVelocity(jawR, out linear, out angular), "the right jaw has a velocity at step " + k);
            // The rate comes from float drive values: 2.4e-7 mm over 0.02 s.
            Check(Math.Abs(linear.x - expected) < 1e-4 * Math.Abs(expected) + 2e-5, "step " + k + ": jaw at " + linear.x + " m/s, closed form " + expected);
            Check(angular.magnitude < 1e-6, "a sliding jaw does not turn");
            Vector3 plunger;
            g.Mechanism.GetLinkVelocity(g.Links[0], out plunger, out angular);
            Check(Math.Abs(plunger.y - rate) < 2e-5 && Math.Abs(plunger.x) < 1e-6, "the plunger moves at its drive's rate: " + plunger.y);
        }
        Check(body.moves == 22, "the kinematic Rigidbody was moved by MovePosition and MoveRotation at every solve: " + body.moves);
        Check(!g.Mechanism.GetLinkVelocity(new GameObject("stranger").transform, out linear, out angular), "not a link: no velocity");
    }

    // A link's pose in its mechanism's base frame.
    static Vector3 RelativePosition(Transform baseFrame, Transform link) { return Quaternion.Inverse(baseFrame.rotation) * (link.position - baseFrame.position); }
    static Quaternion RelativeRotation(Transform baseFrame, Transform link) { return Quaternion.Inverse(baseFrame.rotation) * link.rotation; }

    static double Apart(Quaternion a, Quaternion b)
    {
        double dot = Math.Abs(a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w);
        return 1.0 - Math.Min(1.0, dot);
    }

    const double kFloatMetres = 2e-6;  // float positions of about a metre, composed through a hierarchy

    static void ExpectSameRelativePoses(Transform baseA, Transform[] linksA, Transform baseB, Transform[] linksB, string what)
    {
        double worst = 0, worstTurn = 0;
        for (int i = 0; i < linksA.Length; ++i)
        {
            worst = Math.Max(worst, (RelativePosition(baseA, linksA[i]) - RelativePosition(baseB, linksB[i])).magnitude);
            worstTurn = Math.Max(worstTurn, Apart(RelativeRotation(baseA, linksA[i]), RelativeRotation(baseB, linksB[i])));
        }
        Check(worst < kFloatMetres && worstTurn < 1e-6, what + ": links apart by " + worst + " m, " + worstTurn + " in rotation");
    }

    static void AMovedMechanismCarriesItsLinks()
    {
        Gripper still = BuildGripper("still", null), moving = BuildGripper("moving", null);
        Transform carriage = moving.Mechanism.transform;
        for (int k = 1; k <= 8; ++k)
        {
            carriage.position = new Vector3(0.3f * k, 0.1f * k, -0.2f * k);
            carriage.rotation = Quaternion.AngleAxis(17f * k, new Vector3(0.3f, 1f, 0.2f));
            float z = -2f * k;
            still.Plunger.driveValue = moving.Plunger.driveValue = z;
            still.Mechanism.SolveNow();
            moving.Mechanism.SolveNow();
            Check(moving.Mechanism.converged, "moved gripper converged at step " + k);
            ExpectSameRelativePoses(still.Mechanism.transform, still.Links, carriage, moving.Links, "step " + k);
        }
    }

    // The sample's DeltaRobot robot (Samples~/DeltaRobot), so that the sample is what these tests build.
    static DeltaRobot BuildDelta(string name, bool nested) { return DeltaRobotBuilder.Build(name, nested); }

    static void DriveDelta(DeltaRobot d, int k)
    {
        for (int i = 0; i < 3; ++i) d.Motors[i].driveValue = (float)(20 * Math.Sin(2 * Math.PI * k / 200 * 10 + 2 * Math.PI * i / 3));
    }

    static void ANestedDeltaEndsWhereTheFlatOneDoes()
    {
        DeltaRobot flat = BuildDelta("flat", false), nested = BuildDelta("nested", true);
        for (int k = 1; k <= 6; ++k)
        {
            DriveDelta(flat, k);
            DriveDelta(nested, k);
            flat.Mechanism.SolveNow();
            nested.Mechanism.SolveNow();
            Check(flat.Mechanism.converged && nested.Mechanism.converged, "both converged at step " + k);
            double worst = 0;
            for (int i = 0; i < flat.Links.Length; ++i) worst = Math.Max(worst, (flat.Links[i].position - nested.Links[i].position).magnitude);
            Check(worst < kFloatMetres, "step " + k + ": the nested links are " + worst + " m from the flat ones");
        }
    }

    static void SolveNowInEditModeAndTheConvergedSignal()
    {
        Gripper g = BuildGripper("edit_mode_gripper", null, false);  // nothing built it: edit mode, no OnEnable
        var seen = new List<bool>();
        g.Mechanism.ConvergedChanged += c => seen.Add(c);
        int unityEvents = 0;
        g.Mechanism.onConvergedChanged.AddListener(c => ++unityEvents);
        g.Plunger.driveValue = -5f;
        g.Mechanism.SolveNow();
        Check(g.Mechanism.converged, "an edit-mode Solve Now converged");
        g.Mechanism.SolveNow();                  // converged again: no change, no signal
        g.Plunger.driveValue = 40f;              // 70 mm: the links are 50 long
        g.Mechanism.SolveNow();
        g.Plunger.driveValue = -2f;
        g.Mechanism.SolveNow();
        Check(seen.Count == 3 && seen[0] && !seen[1] && seen[2], "signals on each change: " + string.Join(",", seen));
        Check(unityEvents == 3, "the UnityEvent fires with the C# event: " + unityEvents);
    }

    static void UndoThroughTheSnapshotContinuesAsATwin()
    {
        Gripper g = BuildGripper("undo_gripper", null), twin = BuildGripper("twin_gripper", null);
        foreach (Gripper x in new[] { g, twin })
        {
            x.Plunger.driveValue = -4f;
            x.Mechanism.SolveNow();
        }
        byte[] undo = g.Mechanism.SaveState();
        for (int k = 1; k <= 5; ++k)  // jogged by an editor's slider
        {
            g.Plunger.driveValue = -4f - 2f * k;
            g.Mechanism.SolveNow();
        }
        g.Mechanism.RestoreState(undo);
        Check(g.Plunger.driveValue == twin.Plunger.driveValue, "the drive is back at " + twin.Plunger.driveValue + ": " + g.Plunger.driveValue);
        for (int k = 1; k <= 4; ++k)
        {
            foreach (Gripper x in new[] { g, twin })
            {
                x.Plunger.driveValue = -4f + 1f * k;
                x.Mechanism.SolveNow();
            }
            for (int i = 0; i < g.Links.Length; ++i)
            {
                Vector3 a = RelativePosition(g.Mechanism.transform, g.Links[i]), b = RelativePosition(twin.Mechanism.transform, twin.Links[i]);
                Check(a.x == b.x && a.y == b.y && a.z == b.z, "after the undo, step " + k + ": link " + i + " where the twin's is");
            }
        }
    }

    // What Unity's Undo does with EditorActions.Jog: Undo.RecordObject copies the serialized fields (the
    // mechanism's editorState, the drive, the links' poses) before the change; Undo writes them back
    // and calls undoRedoPerformed, which restores the native state from editorState.
    static void UnityUndoOfAJogIsExact()
    {
        Gripper g = BuildGripper("jogged_gripper", null), twin = BuildGripper("unjogged_gripper", null);
        foreach (Gripper x in new[] { g, twin })
        {
            x.Plunger.driveValue = -3f;
            x.Mechanism.SolveNow();
        }
        g.Mechanism.RecordEditorState();
        byte[] recordedState = g.Mechanism.editorState;
        float recordedDrive = g.Plunger.driveValue;
        var recordedPositions = new Vector3[g.Links.Length];
        var recordedRotations = new Quaternion[g.Links.Length];
        for (int i = 0; i < g.Links.Length; ++i)
        {
            recordedPositions[i] = g.Links[i].position;
            recordedRotations[i] = g.Links[i].rotation;
        }
        g.Plunger.driveValue = -11f;  // the jog
        g.Mechanism.SolveNow();
        g.Mechanism.RecordEditorState();
        Check(g.Mechanism.editorState != recordedState, "the jog recorded a new state");
        g.Mechanism.editorState = recordedState;  // Undo
        g.Plunger.driveValue = recordedDrive;
        for (int i = 0; i < g.Links.Length; ++i) g.Links[i].SetPositionAndRotation(recordedPositions[i], recordedRotations[i]);
        g.Mechanism.OnUndoRedo();
        for (int k = 1; k <= 4; ++k)
        {
            foreach (Gripper x in new[] { g, twin })
            {
                x.Plunger.driveValue = -3f - 1.5f * k;
                x.Mechanism.SolveNow();
            }
            for (int i = 0; i < g.Links.Length; ++i)
            {
                Vector3 a = RelativePosition(g.Mechanism.transform, g.Links[i]), b = RelativePosition(twin.Mechanism.transform, twin.Links[i]);
                Check(a.x == b.x && a.y == b.y && a.z == b.z, "after Unity's undo, step " + k + ": link " + i + " where the twin's is");
            }
        }
    }

    // From 0 to 100 at speed 20 and acceleration 10: 2 s up to speed (20 travelled), 3 s at it (60),
    // 2 s down (20): there at 7 s. To 10: a triangle, peak sqrt(a d) = 10 at 1 s, there at 2 s.
    static void DriveRampsFollowTheirClosedForms()
    {
        foreach (var leg in new[] { new { To = 100.0, Arrival = 7.0, Peak = 20.0 }, new { To = 10.0, Arrival = 2.0, Peak = 10.0 } })
        {
            var ramp = new DriveRamp();
            ramp.Reset(0);
            const double dt = 1e-3;
            double t = 0, peak = 0, lastRate = 0, worstJerk = 0;
            while (ramp.Value != leg.To && t < 20)
            {
                ramp.Step(leg.To, 20, 10, dt);
                t += dt;
                peak = Math.Max(peak, ramp.Rate);
                // On arrival it comes to rest from the last step's rate, which is one step's change.
                worstJerk = Math.Max(worstJerk, Math.Abs(ramp.Rate - lastRate) - 10 * dt);
                lastRate = ramp.Rate;
            }
            Check(Math.Abs(t - leg.Arrival) < 2 * dt, "to " + leg.To + ": there at " + t + " s, the closed form's " + leg.Arrival);
            Check(Math.Abs(peak - leg.Peak) < 0.05 && peak <= 20, "to " + leg.To + ": peak rate " + peak + ", the closed form's " + leg.Peak);
            Check(worstJerk <= 1e-9, "the rate never changes faster than the acceleration: " + worstJerk);
        }
        var jump = new DriveRamp();
        jump.Reset(0);
        Check(jump.Step(42, 0, 0, 0.02) == 42, "speed 0: the drive jumps to its value");
        // A gripper's plunger at 5 mm/s: 4 mm in 40 fixed steps of 20 ms, 0.1 mm per step.
        Gripper g = BuildGripper("ramped_gripper", null);
        g.Mechanism.SolveNow();
        g.Plunger.driveSpeed = 5f;
        g.Plunger.driveValue = -10f;
        for (int k = 1; k <= 40; ++k)
        {
            g.Mechanism.SolveNow();
            Check(Math.Abs(g.Plunger.currentValue - (-0.1 * k)) < 1e-4, "step " + k + ": the plunger at " + g.Plunger.currentValue + " mm");
        }
    }

    static void ConfigurationErrorsNameTheObjects()
    {
        Gripper g = BuildGripper("no_body_b", null);
        KinematicJoint loose = Joint(g.Mechanism.transform, KinematicJointType.Revolute, g.Links[0], null, Vector3.zero, Vector3.zero, Vector3.forward);
        try
        {
            g.Mechanism.Rebuild();
            Check(false, "a joint without Body B raises");
        }
        catch (ArgumentException e) { Check(e.Message.Contains(loose.name) && e.Message.Contains("Body B"), e.Message); }
        // A mechanism under the Delta's tool moving one of the Delta's arms: refused, naming both.
        DeltaRobot delta = BuildDelta("delta_with_stowaway", false);
        GameObject stowaway = new GameObject("stowaway");
        stowaway.transform.SetParent(delta.Tool);
        stowaway.AddComponent<KinematicMechanism>();
        Joint(stowaway.transform, KinematicJointType.Revolute, stowaway.transform, delta.Links[0], Vector3.zero, Vector3.zero, Vector3.forward);
        try
        {
            delta.Mechanism.Rebuild();
            Check(false, "a nested mechanism moving the parent's link raises");
        }
        catch (ArgumentException e) { Check(e.Message.Contains("stowaway") && e.Message.Contains("delta_with_stowaway"), e.Message); }
        // A scaled link would be solved at the wrong size: refused, naming it.
        Gripper scaled = BuildGripper("scaled_gripper", null);
        scaled.Links[0].localScale = new Vector3(2, 2, 2);
        try
        {
            scaled.Mechanism.Rebuild();
            Check(false, "a scaled link raises");
        }
        catch (ArgumentException e) { Check(e.Message.Contains(scaled.Links[0].name) && e.Message.Contains("scaled"), e.Message); }
        // Riding on the tool as its base is what nesting is for: a mounted gripper is not absorbed.
        DeltaRobot carrier = BuildDelta("carrier", false), bare = BuildDelta("bare", false);
        Gripper mounted = BuildGripper("mounted_on_carrier", carrier.Tool);
        carrier.Mechanism.Rebuild();
        Check(carrier.Mechanism.GetActiveJointCount() == bare.Mechanism.GetActiveJointCount(),
              "the carrier keeps its own drives: " + carrier.Mechanism.GetActiveJointCount() + ", as a bare Delta's " + bare.Mechanism.GetActiveJointCount());
        Check(mounted.Mechanism.GetActiveJointCount() == 1, "the mounted gripper its one");
    }

    static void GripperInverseInUnityCoordinates()
    {
        Gripper g = BuildGripper("inverse_gripper", null);
        Transform jaw = g.Links[4];
        g.Plunger.driveValue = -10f;
        g.Mechanism.SolveNow();
        Vector3 reached = jaw.position;
        g.Plunger.driveValue = 0f;
        g.Mechanism.SolveNow();
        Check(g.Mechanism.GetActiveJointCount() == 1, "one active joint");
        Vector3 before = jaw.position;
        var values = new double[1];
        Check(g.Mechanism.SolveInverse(jaw, Vector3.zero, reached, values), "the jaw's earlier place is reachable");
        Check(Math.Abs(values[0] - (-10.0)) < 1e-3, "the plunger's value for it in mm: " + values[0]);
        Check(jaw.position.x == before.x && jaw.position.y == before.y && jaw.position.z == before.z && g.Plunger.driveValue == 0f,
              "the query moved nothing");
        Check(g.Mechanism.DriveToPosition(jaw, Vector3.zero, reached), "driven there");
        Check((jaw.position - reached).magnitude < 1e-6f, "the jaw is there");
        Check(Math.Abs(g.Plunger.driveValue - (-10f)) < 1e-3f, "the drive stays where the solve put it: " + g.Plunger.driveValue);
        g.Mechanism.SolveNow();
        Check((jaw.position - reached).magnitude < 1e-6f, "a later solve does not snap the drive back");
    }

    static void AGripperOnADeltaFollowsItsTool()
    {
        DeltaRobot delta = BuildDelta("delta", false);
        Gripper mounted = BuildGripper("mounted", delta.Tool), alone = BuildGripper("alone", null);
        for (int k = 1; k <= 6; ++k)
        {
            DriveDelta(delta, k);
            delta.Mechanism.SolveNow();  // the tool moves, and the mounted gripper's base with it
            mounted.Plunger.driveValue = alone.Plunger.driveValue = -3f * k;
            mounted.Mechanism.SolveNow();
            alone.Mechanism.SolveNow();
            Check(mounted.Mechanism.converged, "mounted gripper converged at step " + k);
            ExpectSameRelativePoses(alone.Mechanism.transform, alone.Links, delta.Tool, mounted.Links, "step " + k);
        }
    }

    // A scene saved before the inspector moved to millimetres: its joints' lengths in metres and no unit
    // system (0). Loading (OnAfterDeserialize) converts them once; the gripper then solves as one built
    // in millimetres, and a second load changes nothing.
    static void AGripperSavedInMetresLoadsInMillimetres()
    {
        Gripper current = BuildGripper("millimetre_gripper", null), legacy = BuildGripper("metre_gripper", null, false);
        KinematicJoint[] joints = legacy.Mechanism.GetComponentsInChildren<KinematicJoint>();
        KinematicJoint[] expected = current.Mechanism.GetComponentsInChildren<KinematicJoint>();
        foreach (KinematicJoint j in joints)
        {
            j.anchorA = j.anchorA * 0.001f;
            j.anchorB = j.anchorB * 0.001f;
            j.unitSystem = 0;
        }
        legacy.Plunger.driveValue = current.Plunger.driveValue = -3f;
        legacy.Plunger.driveValue *= 0.001f;
        legacy.Plunger.driveSpeed = 0.002f;
        current.Plunger.driveSpeed = 2f;
        for (int pass = 0; pass < 2; ++pass)
            foreach (KinematicJoint j in joints) j.OnAfterDeserialize();
        for (int i = 0; i < joints.Length; ++i)
        {
            Check((joints[i].anchorA - expected[i].anchorA).magnitude < 1e-4f && (joints[i].anchorB - expected[i].anchorB).magnitude < 1e-4f,
                  joints[i].name + "'s anchors in mm: " + joints[i].anchorA.x + ", " + joints[i].anchorA.y + ", " + joints[i].anchorA.z);
        }
        Check(Math.Abs(legacy.Plunger.driveValue - (-3f)) < 1e-5f && Math.Abs(legacy.Plunger.driveSpeed - 2f) < 1e-5f,
              "the slide's drive in mm and mm/s: " + legacy.Plunger.driveValue + ", " + legacy.Plunger.driveSpeed);
        legacy.Mechanism.Rebuild();
        for (int k = 0; k < 3; ++k)
        {
            legacy.Mechanism.SolveNow();
            current.Mechanism.SolveNow();
            Check(legacy.Mechanism.converged, "the loaded gripper converged at step " + k);
            ExpectSameRelativePoses(current.Mechanism.transform, current.Links, legacy.Mechanism.transform, legacy.Links, "step " + k);
        }
        KinematicTarget target = new GameObject("legacy_target").AddComponent<KinematicTarget>();
        target.localPoint = new Vector3(0.01f, 0.02f, 0.03f);
        target.unitSystem = 0;
        target.OnAfterDeserialize();
        Check((target.localPoint - new Vector3(10, 20, 30)).magnitude < 1e-4f, "a target's local point in mm");
    }
}
