"""``mjship validate``: comparative physics checks against closed forms, published tables and
peer codes. :mod:`.registry` holds the ``@check`` decorator, the check list and the report
writer; the ``checks_*`` modules (hydrostatics, waves, sections, strip, timedomain, rolldamping,
flooding) hold the checks, each naming its reference and tolerance."""
