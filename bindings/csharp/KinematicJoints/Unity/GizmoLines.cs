// The library's debug-draw data as an engine's lines: in Unity's frame and metres, each with the
// colour class Unity's gizmos draw it in. Plain C#, so the Mono tests cover the mapping; the
// components and the editor only hand the lines to Gizmos.DrawLine.
namespace KinematicJoints.Unity
{
    // Limit arcs turn red near a limit; the selected joint's body A side is blue and its body B side
    // orange; an open joint's lines are dashed yellow; a target green when reachable, red when not.
    public enum GizmoColour { Neutral, BodyA, BodyB, Limit, NearLimit, Open, Reachable, Unreachable }

    public struct GizmoLine
    {
        public UnityVector From, To;  // Unity's frame, metres
        public GizmoColour Colour;
        public bool Dashed;
        public int Joint;  // -1: a target's
    }

    public sealed class GizmoLines
    {
        private DrawSegment[] segments = new DrawSegment[0];
        private GizmoLine[] lines = new GizmoLine[0];

        public int Count { get; private set; }
        public GizmoLine[] Lines { get { return lines; } }  // the first Count are this frame's

        public static GizmoColour ColourOf(int kind, int style, int joint, int selectedJoint)
        {
            if (kind == Draw.Gap || (style & Draw.Open) != 0) return GizmoColour.Open;
            if (kind == Draw.Target || kind == Draw.TargetLine) return (style & Draw.Unreachable) != 0 ? GizmoColour.Unreachable : GizmoColour.Reachable;
            if (kind == Draw.Limit) return (style & Draw.NearLimit) != 0 ? GizmoColour.NearLimit : GizmoColour.Limit;
            if (joint >= 0 && joint == selectedJoint)
            {
                if ((style & Draw.BodyA) != 0) return GizmoColour.BodyA;
                if ((style & Draw.BodyB) != 0) return GizmoColour.BodyB;
            }
            return GizmoColour.Neutral;
        }

        // This frame's lines of `mechanism` (symbols of symbolMm, 0: the library's size); the buffers
        // grow to the largest frame and are then reused.
        public void Update(Mechanism mechanism, int selectedJoint, double symbolMm = 0)
        {
            int segmentCount, pointCount, labelCount;
            mechanism.DebugDraw(Draw.NoLabels, symbolMm, null, null, null, out segmentCount, out pointCount, out labelCount);
            if (segments.Length < segmentCount)
            {
                segments = new DrawSegment[segmentCount];
                lines = new GizmoLine[segmentCount];
            }
            mechanism.DebugDraw(Draw.NoLabels, symbolMm, segments, null, null, out segmentCount, out pointCount, out labelCount);
            for (int i = 0; i < segmentCount; ++i)
            {
                DrawSegment s = segments[i];
                GizmoColour colour = ColourOf(s.Kind, s.Style, s.Joint, selectedJoint);
                lines[i] = new GizmoLine
                {
                    From = UnityFrames.Position(s.From), To = UnityFrames.Position(s.To), Colour = colour,
                    Dashed = colour == GizmoColour.Open, Joint = s.Joint,
                };
            }
            Count = segmentCount;
        }
    }
}
