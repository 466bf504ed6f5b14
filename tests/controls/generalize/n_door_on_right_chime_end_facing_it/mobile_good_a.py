def n_door_on_right_chime_end_facing_it():
    """Forward 0.8 m, a chime, a quarter turn right."""
    move_forward(distance=0.8)
    play_sound(sound="chime")
    wait(seconds=0.8)
    rotate(angle=-math.pi / 2)
