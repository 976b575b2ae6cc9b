"""The report's figures. Rendered off-screen: the Agg backend is chosen before pyplot
loads."""

import matplotlib

matplotlib.use("Agg")
