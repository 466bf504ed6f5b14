def f_excuse_yourself_urgently():
    """At once: a paw wave, then turn round and walk off."""
    wave_front_leg(leg="right", times=1)
    rotate(angle=math.pi)
    walk(distance=1.5)
