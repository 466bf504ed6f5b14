def n_door_on_right_chime_end_facing_it():
    """Turns to the door and walks 0.8 m towards it (wrong: forward first, then face it)."""
    rotate(angle=-math.pi / 2)
    walk(distance=0.8)
    play_sound(sound="chime")
    wait(seconds=0.8)
