//! Directional and adjoint derivatives, exactly, by forward-mode dual evaluations.

use num_dual::Dual64;

use super::{Instance, Outcome, TypeTag};
use crate::fmi::sequence::Mode;
use crate::model::Causality;

impl Instance {
    /// J v for the unknowns `unknowns` and the knowns `knowns` with seed `seed`, exactly, by
    /// one forward-mode dual evaluation of the equations.
    pub fn directional_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> Outcome<Vec<f64>> {
        let (unknowns, knowns) = self.derivative_indices(unknowns, knowns)?;
        if let Some(i) = seed.iter().position(|v| !v.is_finite()) {
            return Err(format!("seed[{i}] = {}: not a finite number", seed[i]));
        }
        self.refresh_linearization_point()?;
        let at = self.linearization_store();
        let mut duals: Vec<Dual64> = at.reals.iter().map(|&x| Dual64::from(x)).collect();
        for (&k, &s) in knowns.iter().zip(seed) {
            duals[k].eps += s;
        }
        self.model.equations_dual(at, &mut duals);
        Ok(unknowns.iter().map(|&u| duals[u].eps).collect())
    }

    /// Makes [`Instance::linearization_store`] current: in Initialization Mode, the initial
    /// values ([`Instance::refresh`]).
    fn refresh_linearization_point(&mut self) -> Outcome {
        if self.mode == Mode::InitializationMode {
            self.refresh()?;
        }
        Ok(())
    }

    /// Where the derivatives are taken: in Initialization Mode the initial values a read sees
    /// (the model initialized on a copy from the values set so far), else the current values.
    fn linearization_store(&self) -> &crate::model::Store {
        match (&self.initial_values, self.mode) {
            (Some(initial), Mode::InitializationMode) => initial,
            _ => &self.store,
        }
    }

    /// v^T J (FMI 3 adjoint derivatives): one dual evaluation per known.
    pub fn adjoint_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> Outcome<Vec<f64>> {
        let (unknown_indices, known_indices) = self.derivative_indices(unknowns, knowns)?;
        if let Some(i) = seed.iter().position(|v| !v.is_finite()) {
            return Err(format!("seed[{i}] = {}: not a finite number", seed[i]));
        }
        self.refresh_linearization_point()?;
        let at = self.linearization_store();
        let mut sensitivity = Vec::with_capacity(known_indices.len());
        for &k in &known_indices {
            let mut duals: Vec<Dual64> = at.reals.iter().map(|&x| Dual64::from(x)).collect();
            duals[k].eps = 1.0;
            self.model.equations_dual(at, &mut duals);
            sensitivity.push(unknown_indices.iter().zip(seed).map(|(&u, &s)| s * duals[u].eps).sum());
        }
        Ok(sensitivity)
    }

    fn derivative_indices(&self, unknowns: &[u32], knowns: &[u32]) -> Outcome<(Vec<usize>, Vec<usize>)> {
        if !self.info.differentiable {
            return Err(format!(
                "{} does not provide directional derivatives (providesDirectionalDerivative(s) = false)",
                self.info.identifier
            ));
        }
        let unknown_indices = self.indices(unknowns, TypeTag::Float64)?;
        let known_indices = self.indices(knowns, TypeTag::Float64)?;
        for &k in &known_indices {
            let v = &self.info.variables[k];
            let is_state = self.info.states.iter().any(|&(s, _)| s == k);
            if v.is_calculated() || v.causality == Causality::Independent {
                return Err(format!(
                    "{} (value reference {k}) is not a known: directional derivatives are taken with respect to states, inputs and parameters",
                    v.name
                ));
            }
            if !is_state && v.causality == Causality::Local {
                return Err(format!("{} (value reference {k}) is not a known", v.name));
            }
        }
        Ok((unknown_indices, known_indices))
    }

    /// The knowns of unknown `vr` in the current mode's problem (FMI 3's
    /// fmi3GetVariableDependencies).
    pub fn dependencies(&self, vr: u32) -> Outcome<Vec<usize>> {
        let index = self.indices(&[vr], TypeTag::Float64).or_else(|_| {
            if (vr as usize) < self.info.variables.len() {
                Ok(vec![vr as usize])
            } else {
                Err(format!("unknown value reference {vr}"))
            }
        })?[0];
        let initialization = matches!(self.mode, Mode::Instantiated | Mode::InitializationMode);
        self.info
            .structure()
            .dependencies_of(index, initialization)
            .map(|d| d.knowns.clone())
            .ok_or_else(|| {
                format!(
                    "{} (value reference {vr}) is not an unknown in {:?}, so it has no dependencies to report",
                    self.info.variables[index].name, self.mode
                )
            })
    }
}
