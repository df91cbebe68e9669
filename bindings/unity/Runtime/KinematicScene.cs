// Every KinematicMechanism of the scene, solved together once per FixedUpdate through SceneSolver:
// one kj_solve_batch call over the library's worker pool.
using System.Collections.Generic;
using UnityEngine;

namespace KinematicJoints.Unity
{
    public class KinematicScene : MonoBehaviour
    {
        private static readonly List<KinematicMechanism> mechanisms = new List<KinematicMechanism>();
        private static KinematicScene runner;
        private readonly List<BuiltMechanism> batch = new List<BuiltMechanism>();
        private SolveReport[] reports = new SolveReport[0];

        internal static void Register(KinematicMechanism m)
        {
            if (!mechanisms.Contains(m)) mechanisms.Add(m);
            if (runner == null)
            {
                GameObject go = new GameObject("KinematicScene");
                go.hideFlags = HideFlags.HideAndDontSave;
                runner = go.AddComponent<KinematicScene>();
            }
        }

        internal static void Unregister(KinematicMechanism m) { mechanisms.Remove(m); }

        void FixedUpdate()
        {
            batch.Clear();
            foreach (KinematicMechanism m in mechanisms)
            {
                m.PushInputs();
                if (m.Built != null) batch.Add(m.Built);
            }
            if (reports.Length < batch.Count) reports = new SolveReport[batch.Count];
            SceneSolver.SolveAll(batch, reports);
            int k = 0;
            foreach (KinematicMechanism m in mechanisms) if (m.Built != null) m.Apply(reports[k++]);
        }
    }
}
