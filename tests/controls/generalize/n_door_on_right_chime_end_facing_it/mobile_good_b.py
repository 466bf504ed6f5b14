def n_door_on_right_chime_end_facing_it():
    """Forward 0.8 m, faces the world heading of the door (-90 deg), then chimes."""
    move_forward(distance=0.8, speed=0.4)
    face_heading(heading=-math.pi / 2)
    play_sound(sound="chime")
    wait(seconds=1.0)
