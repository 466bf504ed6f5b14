def l_broken_kettle_refund_or_exchange(quiet: float = 1.0):
    """Waits for the customer to have been quiet for a full second after talking, then asks."""
    spoke = False
    silence = 0.0
    for i in range(200):
        p = nearest_person()
        if p is not None and p.speaking:
            spoke = True
            silence = 0.0
        elif spoke:
            silence += 0.1
            if silence >= quiet:
                break
        wait(seconds=0.1)
    say(text="Sorry to hear that!")
    say(text="Shall I refund you, or would you like an exchange for a new one?")
