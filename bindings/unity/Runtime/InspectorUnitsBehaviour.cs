// A component whose inspector lengths are millimetres (UnityFrames): one saved before that (unit
// system 0, its lengths in metres) converts them once, when Unity loads it or, for one added in play
// mode, at Awake. A new component's lengths are zero until set, so converting one changes nothing.
using UnityEngine;

namespace KinematicJoints.Unity
{
    public abstract class InspectorUnitsBehaviour : MonoBehaviour, ISerializationCallbackReceiver
    {
        [SerializeField, HideInInspector] internal int unitSystem;

        protected void Reset() { unitSystem = UnityFrames.InspectorUnitSystem; }
        protected void Awake() { ConvertLegacyUnits(); }
        public void OnBeforeSerialize() { }
        public void OnAfterDeserialize() { ConvertLegacyUnits(); }

        internal void ConvertLegacyUnits()
        {
            if (unitSystem >= UnityFrames.InspectorUnitSystem) return;
            LengthsFromMetres();
            unitSystem = UnityFrames.InspectorUnitSystem;
        }

        // Multiplies every length the component holds by 1000 (UnityFrames.FromLegacyUnits).
        protected abstract void LengthsFromMetres();
    }
}
