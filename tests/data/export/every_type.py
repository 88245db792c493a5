"""A slave with every pythonfmu variable type as parameter, input and output."""

from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real, String


class EveryType(Fmi2Slave):
    """Each output follows its input: r_out = 2 r_in + r_par, i_out = i_in + i_par,
    b_out = b_in != b_par, s_out = s_par + s_in."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.r_par, self.i_par, self.b_par, self.s_par = 0.5, 3, True, "wave-"
        self.r_in, self.i_in, self.b_in, self.s_in = 1.0, 2, False, "a"
        self.r_out, self.i_out, self.b_out, self.s_out = 0.0, 0, False, ""
        for kind, suffix in ((Real, "r"), (Integer, "i"), (Boolean, "b"), (String, "s")):
            # a Real may change continuously; the others only at communication points
            changes = (Fmi2Variability.continuous if kind is Real
                       else Fmi2Variability.discrete)
            self.register_variable(kind(f"{suffix}_par", causality=Fmi2Causality.parameter,
                                        variability=Fmi2Variability.tunable))
            self.register_variable(kind(f"{suffix}_in", causality=Fmi2Causality.input,
                                        variability=changes))
            self.register_variable(kind(f"{suffix}_out", causality=Fmi2Causality.output,
                                        variability=changes))

    def do_step(self, current_time, step_size):
        self.r_out = 2.0 * self.r_in + self.r_par
        self.i_out = self.i_in + self.i_par
        self.b_out = self.b_in != self.b_par
        self.s_out = self.s_par + self.s_in
        return True
