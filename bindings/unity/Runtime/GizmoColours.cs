// The colours of the gizmo classes (GizmoLines), as the replaced product draws them.
using UnityEngine;

namespace KinematicJoints.Unity
{
    public static class GizmoColours
    {
        public static Color Of(GizmoColour colour)
        {
            switch (colour)
            {
                case GizmoColour.BodyA: return new Color(0.2f, 0.45f, 1f);
                case GizmoColour.BodyB: return new Color(1f, 0.55f, 0.1f);
                case GizmoColour.Limit: return new Color(1f, 0.75f, 0.2f);
                case GizmoColour.NearLimit: return Color.red;
                case GizmoColour.Open: return Color.yellow;
                case GizmoColour.Reachable: return Color.green;
                case GizmoColour.Unreachable: return Color.red;
                default: return Color.white;
            }
        }
    }
}
