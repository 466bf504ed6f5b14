def n_hospital_corridor_thank_after_step_aside():
    """Asks and thanks in the same breath before they have moved (wrong: thank them once they've stepped aside)."""
    move_forward(distance=0.6)
    say(text="Excuse me, thank you!")
    wait(seconds=2.0)
    navigate_to(x=4.5, y=-0.4)
