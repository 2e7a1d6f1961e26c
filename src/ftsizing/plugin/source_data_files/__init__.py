"""Source data of ftsizing's configurations (``fastoad gen_inputs CONF SOURCE``)."""
