"""Sample FAST-OAD configurations of ftsizing (``fastoad gen_conf ... -p ftsizing``)."""
