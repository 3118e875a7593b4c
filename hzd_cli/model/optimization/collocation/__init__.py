"""One step of a hybrid system's closed loop as a sparse NLP (Hermite-Simpson direct collocation).

* :mod:`~.transcription` – the NLP: variables, rows, cost, in solver scaling (the SparseNLP);
* :mod:`~.layout`, :mod:`~.variables` – the decision variables, their scales and bounds;
* :mod:`~.domain_plan` – what each domain and its leaving edge contribute;
* :mod:`~.hermite_simpson` – the mesh and the defects;
* :mod:`~.point_rows` – equations of motion, held contacts, closed-loop outputs at every point;
* :mod:`~.closed_loop_rows` – the outputs' rows and their exact derivatives (shared);
* :mod:`~.admissibility_rows` – forces, friction cones, clearance (Zhao (15), RC9-10);
* :mod:`~.edge_rows` – guards, impacts, resets, periodicity, PHZD entry conditions;
* :mod:`~.step_rows` – rows of the whole step (anchor, tau offset, step length and time);
* :mod:`~.costs` – the references' costs (Zhao (57));
* :mod:`~.rows` – row groups with their derivative blocks and the assembled Jacobian;
* :mod:`~.initial_guess` – starts: a simulated step, or a reconstruction from walking functions;
* :mod:`~.settings` – the problem's constants.
"""
