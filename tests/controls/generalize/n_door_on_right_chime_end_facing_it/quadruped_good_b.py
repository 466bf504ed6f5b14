def n_door_on_right_chime_end_facing_it():
    """Walks 0.8 m, faces a point far to the right of the start line, chimes."""
    walk(distance=0.8, speed=0.6)
    face_point(x=0.8, y=-5.0)
    play_sound(sound="chime")
    wait(seconds=1.0)
