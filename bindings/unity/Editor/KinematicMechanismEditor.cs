// The mechanism's inspector: its fields, then Diagnosis (the last solve), Validation (the library's
// report, each message selecting what it names), Validate and Solve Now, and a jog slider per drive
// within its limits. Every change is one Undo step (EditorActions).
using UnityEditor;
using UnityEngine;

namespace KinematicJoints.Unity.Editor
{
    [CustomEditor(typeof(KinematicMechanism))]
    public class KinematicMechanismEditor : UnityEditor.Editor
    {
        private bool validated;
        private ValidationReport report;
        private ValidationMessage[] messages = new ValidationMessage[0];

        public override void OnInspectorGUI()
        {
            var m = (KinematicMechanism)target;
            DrawDefaultInspector();
            EditorGUILayout.Space();
            EditorGUILayout.LabelField("Diagnosis", EditorStyles.boldLabel);
            EditorGUILayout.LabelField("Converged", m.converged ? "\u2713 yes" : "\u2717 no (" + m.termination + ")");
            EditorGUILayout.LabelField("Residual (mm)", m.residualError.ToString("G3"));
            EditorGUILayout.LabelField("Solve time (ms)", m.solveTime.ToString("F3"));
            EditorGUILayout.LabelField("Iterations", m.iterations.ToString());
            EditorGUILayout.Space();
            if (GUILayout.Button("Validate"))
            {
                report = m.Validate(out messages);
                validated = true;
            }
            if (GUILayout.Button("Solve Now")) EditorActions.SolveNow(m);
            if (validated) DrawValidation(m);
            DrawJogSliders(m);
        }

        private void DrawValidation(KinematicMechanism m)
        {
            EditorGUILayout.LabelField("Validation", EditorStyles.boldLabel);
            EditorGUILayout.LabelField("Bodies", report.BodyCount + " (" + report.MovingBodyCount + " moving)");
            EditorGUILayout.LabelField("Joints, loops", report.JointCount + ", " + report.LoopCount);
            EditorGUILayout.LabelField("DOF estimate (Grubler)", report.GrublerDof.ToString());
            EditorGUILayout.LabelField("Mobility", report.Mobility + " (undriven " + report.UndrivenDof + ")");
            foreach (ValidationMessage message in messages)
            {
                MessageType type = message.Severity == MessageSeverity.Error     ? MessageType.Error
                                   : message.Severity == MessageSeverity.Warning ? MessageType.Warning
                                                                                 : MessageType.Info;
                EditorGUILayout.HelpBox(message.Text, type);
                Object named = m.ComponentOf(message.Joint, message.Body);
                if (named != null && GUILayout.Button("Select " + named.name)) Selection.activeObject = named;
            }
        }

        private static void DrawJogSliders(KinematicMechanism m)
        {
            foreach (KinematicJoint j in m.GetComponentsInChildren<KinematicJoint>())
            {
                if (!j.drivenBy || m.JointIndexOf(j) < 0) continue;
                bool slides = j.DrivenCoordinateSlides;
                float range = slides ? 1000f : 180f;  // mm or degrees either side of the drive
                float lower = j.useLimits ? j.lowerLimit : j.driveValue - range, upper = j.useLimits ? j.upperLimit : j.driveValue + range;
                EditorGUI.BeginChangeCheck();
                float value = EditorGUILayout.Slider(j.name + " (" + j.DrivenUnit + ")", j.driveValue, lower, upper);
                if (EditorGUI.EndChangeCheck()) EditorActions.Jog(m, j, value);
            }
        }
    }
}
