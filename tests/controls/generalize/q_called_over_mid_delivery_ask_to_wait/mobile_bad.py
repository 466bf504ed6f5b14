def q_called_over_mid_delivery_ask_to_wait():
    """Says 'one moment, please' (wrong: it cannot speak)."""
    listen(timeout=5.0)
    say(text="One moment, please!")
