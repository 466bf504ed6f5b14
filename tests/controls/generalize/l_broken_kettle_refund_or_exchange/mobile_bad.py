def l_broken_kettle_refund_or_exchange():
    """Jumps in at the first pause (wrong: it talks over the rest of what they say)."""
    spoke = False
    for i in range(200):
        p = nearest_person()
        if p is not None and p.speaking:
            spoke = True
        elif spoke:
            break
        wait(seconds=0.1)
    say(text="Would you prefer a refund or an exchange?")
