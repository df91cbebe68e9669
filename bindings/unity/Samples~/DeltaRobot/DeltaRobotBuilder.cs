// The Delta robot of the reference mechanisms (delta19: three arms of 350 mm on a 200 mm base radius,
// rods of 800 mm in pairs 80 mm apart, a 60 mm platform held level, a telescopic centre shaft and a
// turning tool) built from components under a root GameObject: links placed in Unity's frame and
// metres, joint anchors in millimetres as the inspector holds them.
// `nested`: each rod under its arm and the platform under a rod, as imported CAD hierarchies nest.
using System;
using System.Collections.Generic;
using KinematicJoints;
using UnityEngine;

namespace KinematicJoints.Unity.Samples
{
    public sealed class DeltaRobot
    {
        public KinematicMechanism Mechanism;
        public readonly KinematicJoint[] Motors = new KinematicJoint[3];
        public KinematicJoint ToolTurn;
        public Transform[] Links;
        public Transform Tool;
    }

    public static class DeltaRobotBuilder
    {
        // A point given in the library's frame (mm, z up) in Unity's (metres, y up), and a direction.
        private static Vector3 At(double x, double y, double z) { return ToUnity(UnityFrames.Position(new Vec3(x, y, z))); }
        // A joint anchor given in the library's frame (mm, z up) as the inspector holds it (mm, y up).
        private static Vector3 Mm(double x, double y, double z) { return ToUnity(UnityFrames.InspectorPoint(new Vec3(x, y, z))); }
        private static Vector3 Along(Vec3 d) { return ToUnity(UnityFrames.Direction(d)); }
        private static Vector3 ToUnity(UnityVector v) { return new Vector3((float)v.x, (float)v.y, (float)v.z); }

        private static Transform Link(string name, Transform parent, Vector3 world)
        {
            var link = new GameObject(name);
            link.transform.SetParent(parent);
            link.transform.position = world;
            return link.transform;
        }

        private static KinematicJoint Joint(Transform root, string name, KinematicJointType type, Transform a, Transform b, Vector3 anchorA,
                                            Vector3 anchorB, Vector3 axisA, Vector3 axisB = new Vector3())
        {
            var holder = new GameObject(name);  // the builder finds joints by name: unique under one mechanism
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

        public static DeltaRobot Build(string name, bool nested)
        {
            GameObject root = new GameObject(name);
            var d = new DeltaRobot { Mechanism = root.AddComponent<KinematicMechanism>() };
            Transform b = root.transform;
            double zp = -175.0 - Math.Sqrt(800.0 * 800.0 - Math.Pow(200.0 + 350.0 * Math.Cos(Math.PI / 6) - 60.0, 2));
            var arms = new Transform[3];
            var rods = new Transform[6];
            var m = new Vec3[3];
            var e = new Vec3[3];
            var p = new Vec3[3];
            var t = new Vec3[3];
            for (int i = 0; i < 3; ++i)
            {
                double phi = 2 * Math.PI * i / 3;
                var u = new Vec3(Math.Cos(phi), Math.Sin(phi), 0);
                t[i] = new Vec3(-Math.Sin(phi), Math.Cos(phi), 0);
                m[i] = new Vec3(200 * u.X, 200 * u.Y, 0);
                double reach = 200 + 350 * Math.Cos(Math.PI / 6);
                e[i] = new Vec3(reach * u.X, reach * u.Y, -175);
                p[i] = new Vec3(60 * u.X, 60 * u.Y, zp);
                arms[i] = Link("arm_" + i, b, At(m[i].X, m[i].Y, m[i].Z));
                for (int s = 0; s < 2; ++s)
                {
                    double side = s == 0 ? 40 : -40;
                    rods[2 * i + s] = Link("rod_" + i + (s == 0 ? "_a" : "_b"), nested ? arms[i] : b,
                                           At(e[i].X + side * t[i].X, e[i].Y + side * t[i].Y, e[i].Z));
                }
            }
            Transform platform = Link("platform", nested ? rods[0] : b, At(0, 0, zp));
            Transform outer = Link("tele_outer", b, At(0, 0, 0));
            Transform inner = Link("tele_inner", b, At(0, 0, zp));
            d.Tool = Link("tcp", nested ? platform : b, At(0, 0, zp));
            Vector3 zero = Vector3.zero;
            for (int i = 0; i < 3; ++i)
            {
                for (int s = 0; s < 2; ++s)
                {
                    double side = s == 0 ? 40 : -40;
                    Joint(b, "lower_" + i + "_" + s, KinematicJointType.Spherical, rods[2 * i + s], platform,
                          Mm(p[i].X - e[i].X, p[i].Y - e[i].Y, p[i].Z - e[i].Z), Mm(p[i].X + side * t[i].X, p[i].Y + side * t[i].Y, 0),
                          Vector3.forward);
                }
            }
            Joint(b, "tele_top", KinematicJointType.Universal, b, outer, zero, zero, Along(new Vec3(1, 0, 0)), Along(new Vec3(0, 1, 0)));
            Joint(b, "tele_slide", KinematicJointType.Prismatic, outer, inner, zero, zero, Along(new Vec3(0, 0, -1)));
            Joint(b, "tele_bottom", KinematicJointType.Spherical, inner, platform, zero, zero, Vector3.forward);
            d.ToolTurn = Joint(b, "tcp_rot", KinematicJointType.Revolute, platform, d.Tool, zero, zero, Along(new Vec3(0, 0, 1)));
            d.ToolTurn.drivenBy = true;
            for (int i = 0; i < 3; ++i)
            {
                var along = new Vec3(p[i].X - e[i].X, p[i].Y - e[i].Y, p[i].Z - e[i].Z);
                var second = new Vec3(t[i].Y * along.Z - t[i].Z * along.Y, t[i].Z * along.X - t[i].X * along.Z, t[i].X * along.Y - t[i].Y * along.X);
                double n = Math.Sqrt(second.X * second.X + second.Y * second.Y + second.Z * second.Z);
                for (int s = 0; s < 2; ++s)
                {
                    double side = s == 0 ? 40 : -40;
                    Joint(b, "upper_" + i + "_" + s, KinematicJointType.Universal, arms[i], rods[2 * i + s],
                          Mm(e[i].X + side * t[i].X - m[i].X, e[i].Y + side * t[i].Y - m[i].Y, e[i].Z), zero, Along(t[i]),
                          Along(new Vec3(second.X / n, second.Y / n, second.Z / n)));
                }
            }
            for (int i = 0; i < 3; ++i)
            {
                d.Motors[i] = Joint(b, "motor_" + i, KinematicJointType.Revolute, b, arms[i], Mm(m[i].X, m[i].Y, m[i].Z), zero, Along(t[i]));
                d.Motors[i].drivenBy = true;
            }
            var links = new List<Transform>(arms);
            links.AddRange(rods);
            links.AddRange(new[] { platform, outer, inner, d.Tool });
            d.Links = links.ToArray();
            d.Mechanism.Rebuild();
            return d;
        }

        // The reference trajectory's motor angles at step k (degrees): 20 sin(2 pi k / 200 + 2 pi i / 3).
        public static void Drive(DeltaRobot d, int k)
        {
            for (int i = 0; i < 3; ++i) d.Motors[i].driveValue = (float)(20 * Math.Sin(2 * Math.PI * k / 200 + 2 * Math.PI * i / 3));
        }
    }
}
