def n_door_on_right_chime_end_facing_it():
    """Walks 0.8 m, chimes, turns a quarter to the right."""
    walk(distance=0.8)
    play_sound(sound="chime")
    wait(seconds=0.8)
    rotate(angle=-math.pi / 2)
