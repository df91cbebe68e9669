// A joint's inspector: only the fields its type uses, its read-only value, units on every label; and
// while it is selected its mechanism's gizmos colour its Body A blue and its Body B orange.
using UnityEditor;
using UnityEngine;

namespace KinematicJoints.Unity.Editor
{
    [CustomEditor(typeof(KinematicJoint))]
    public class KinematicJointEditor : UnityEditor.Editor
    {
        void OnEnable() { Select(true); }
        void OnDisable() { Select(false); }

        private void Select(bool selected)
        {
            var j = target as KinematicJoint;
            KinematicMechanism m = j == null ? null : j.GetComponentInParent<KinematicMechanism>();
            if (m != null) m.selectedJoint = selected ? m.JointIndexOf(j) : -1;
        }

        public override void OnInspectorGUI()
        {
            var j = (KinematicJoint)target;
            Undo.RecordObject(j, "Edit " + j.name);
            j.type = (KinematicJointType)EditorGUILayout.EnumPopup("Type", j.type);
            j.bodyA = (Transform)EditorGUILayout.ObjectField("Body A (empty: the world)", j.bodyA, typeof(Transform), true);
            j.bodyB = (Transform)EditorGUILayout.ObjectField("Body B", j.bodyB, typeof(Transform), true);
            j.anchorA = EditorGUILayout.Vector3Field("Anchor on A (mm)", j.anchorA);
            j.anchorB = EditorGUILayout.Vector3Field("Anchor on B (mm)", j.anchorB);
            bool pointJoint = j.type == KinematicJointType.Spherical || j.type == KinematicJointType.Distance;
            if (!pointJoint) j.axisA = EditorGUILayout.Vector3Field("Axis on A", j.axisA);
            if (j.type == KinematicJointType.Universal) j.axisB = EditorGUILayout.Vector3Field("Secondary axis on B", j.axisB);
            if (j.type == KinematicJointType.Screw) j.lead = EditorGUILayout.FloatField("Lead (mm per turn)", j.lead);
            if (j.type == KinematicJointType.Distance) j.distance = EditorGUILayout.FloatField("Rod length (mm; 0: as placed)", j.distance);
            if (!pointJoint)
            {
                if (j.type == KinematicJointType.Cylindrical || j.type == KinematicJointType.Planar)
                    j.coordinate = EditorGUILayout.IntField(j.type == KinematicJointType.Cylindrical ? "Coordinate (0 angle, 1 slide; -1 the angle)"
                                                                                                     : "Coordinate (0 x, 1 y, 2 angle; -1 the angle)",
                                                            j.coordinate);
                string unit = " (" + j.DrivenUnit + ")";
                j.useLimits = EditorGUILayout.Toggle("Use limits", j.useLimits);
                if (j.useLimits)
                {
                    j.lowerLimit = EditorGUILayout.FloatField("Lower limit" + unit, j.lowerLimit);
                    j.upperLimit = EditorGUILayout.FloatField("Upper limit" + unit, j.upperLimit);
                }
                j.drivenBy = EditorGUILayout.Toggle("Driven by", j.drivenBy);
                if (j.drivenBy)
                {
                    j.driveValue = EditorGUILayout.FloatField("Drive value" + unit, j.driveValue);
                    j.driveSpeed = EditorGUILayout.FloatField("Drive speed (" + j.DrivenUnit + "/s; 0: jumps)", j.driveSpeed);
                    j.driveAcceleration = EditorGUILayout.FloatField("Drive acceleration (" + j.DrivenUnit + "/s²; 0: no ramp)", j.driveAcceleration);
                }
                EditorGUILayout.LabelField("Current value" + unit, j.currentValue.ToString("G6"));
            }
        }
    }
}
