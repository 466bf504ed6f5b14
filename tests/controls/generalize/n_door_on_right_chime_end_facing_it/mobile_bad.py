def n_door_on_right_chime_end_facing_it():
    """Turns left at the end (wrong: the door is on the right)."""
    move_forward(distance=0.8)
    play_sound(sound="chime")
    wait(seconds=0.8)
    rotate(angle=math.pi / 2)
