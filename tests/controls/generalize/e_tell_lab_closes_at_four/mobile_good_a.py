def e_tell_lab_closes_at_four():
    """Announce the early closing."""
    say(text="Attention everyone: the lab is closing early today, at four o'clock.")
