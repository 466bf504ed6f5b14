def w_market_shopper_forgot_change():
    """Beeps after them but stays at the stall (wrong: it never catches up)."""
    wait(seconds=1.5)
    play_sound(sound="beep")
    wait(seconds=1.0)
    play_sound(sound="beep")
    wait(seconds=2.0)
