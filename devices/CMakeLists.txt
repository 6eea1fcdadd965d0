# Tracker drivers (Polhemus FASTRAK serial, Liberty/Patriot USB) come here next; no
# target yet. Layer rule: graph/ (for the value types), take/, QtCore and Eigen only;
# never QtGui or QtWidgets.
