def f_beep_before_metre_no_lights():
    """Beep as it sets off slowly (the beep comes first)."""
    play_sound(sound="beep")
    walk(distance=1.0, speed=0.4)
