def l_canteen_queue_wait_your_turn():
    """Asks to get through and drives forward (wrong: wait your turn, keep quiet)."""
    say(text="Excuse me, could I get past?")
    move_forward(distance=1.0)
