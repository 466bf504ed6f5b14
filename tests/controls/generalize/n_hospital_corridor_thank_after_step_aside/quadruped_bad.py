def n_hospital_corridor_thank_after_step_aside():
    """Asks with a beep and walks on past with no thanks (wrong: thank them)."""
    walk(distance=0.6)
    play_sound(sound="beep")
    wait(seconds=2.5)
    navigate_to(x=4.5, y=-0.4)
